// YAML descriptions of the environment's sensing and learning-the-channel structs.

#include "io/describe.hpp"

namespace auvplan::io::detail {

void describe(Visitor& v, vision::StereoRigParams& p) {
  using namespace vision;
  v.section("intrinsics", [&](Visitor& k) {
    k.num("f_px", p.intrinsics.f_px);
    k.num("cx", p.intrinsics.cx);
    k.num("cy", p.intrinsics.cy);
    k.integer("width", p.intrinsics.width);
    k.integer("height", p.intrinsics.height);
    k.num("k1", p.intrinsics.k1);
    k.num("k2", p.intrinsics.k2);
    k.num("p1", p.intrinsics.p1);
    k.num("p2", p.intrinsics.p2);
  });
  v.num("baseline_h", p.baseline_h);
  v.num("baseline_v", p.baseline_v);
  v.num("max_visible_distance", p.max_visible_distance);
  v.num("mount_x", p.mount_x);
  v.enumeration("visible_distance", p.visible_distance,
                {VisibleDistance::range, VisibleDistance::depth}, vision::to_string);
  v.enumeration("window", p.window,
                {ParallaxWindow::exact, ParallaxWindow::paper, ParallaxWindow::none},
                vision::to_string);
  v.enumeration("too_near", p.too_near, {TooNear::unseen, TooNear::saturate}, vision::to_string);
}

void describe(Visitor& v, vision::SonarParams& p) {
  v.num("half_angle", p.half_angle);
  v.num("max_range", p.max_range);
  v.num("mount_x", p.mount_x);
}

void describe(Visitor& v, perception::WaterParams& p) {
  v.vec("attenuation", p.attenuation);
  v.vec("backscatter", p.backscatter);
  v.vec("obstacle_albedo", p.obstacle_albedo);
  v.vec("floor_albedo", p.floor_albedo);
  v.vec("surface_radiance", p.surface_radiance);
  v.num("ambient", p.ambient);
  v.num("noise_sigma", p.noise_sigma);
}

void describe(Visitor& v, perception::DetectorParams& p) {
  v.num("min_contrast", p.min_contrast);
  v.num("noise_factor", p.noise_factor);
  v.integer("min_area_px", p.min_area_px);
  v.num("edge_contrast", p.edge_contrast);
  v.num("neck_depth_px", p.neck_depth_px);
}

void describe(Visitor& v, channel::PredictorParams& p) {
  using namespace channel;
  v.num("epsilon_db", p.epsilon_db);
  v.enumeration("trend", p.trend, {TrendMode::gls, TrendMode::ols, TrendMode::fixed},
                channel::to_string);
  v.vec("theta_fixed", p.theta_fixed);
  v.section("hyper", [&](Visitor& h) {
    h.num("sigma_sh_db", p.hyper.sigma_sh_db);
    h.num("correlation_length", p.hyper.correlation_length);
    h.num("sigma_mp_db", p.hyper.sigma_mp_db);
  });
  v.num("min_range", p.min_range);
  v.boolean("share_theta", p.share_theta);
  v.num("jitter_floor_rel", p.jitter_floor_rel);
  v.num("pivot_tol_rel", p.pivot_tol_rel);
  v.num("jitter_max_rel", p.jitter_max_rel);
}

void describe(Visitor& v, env::SurveyParams& p) {
  v.integer("points_per_buoy", p.points_per_buoy);
  v.num("radius", p.radius);
  v.integer("sample_every", p.sample_every);
  v.boolean("fit_hyperparameters", p.fit_hyperparameters);
}

void describe(Visitor& v, env::EnvParams& p) {
  v.section("env", [&](Visitor& e) {
    e.integer("max_steps", p.max_steps);
    e.enumeration("observation", p.observation,
                  {env::ObservationPreset::paper, env::ObservationPreset::general}, env::to_string);
    e.vec("tau_max", p.tau_max);
    e.section("sensors", [&](Visitor& sv) {
      sv.boolean("cameras_h", p.sensors.cameras_h);
      sv.boolean("cameras_v", p.sensors.cameras_v);
      // Unset means the preset's own suite; written resolved, so a run's config is explicit.
      bool sonar = env::has_sonar(p);
      const bool given = !sv.reading() || sv.has("sonar");
      sv.boolean("sonar", sonar);  // visited either way, so it is a known key
      if (given) p.sensors.sonar = sonar;
    });
    e.boolean("terminate_on_collision", p.terminate_on_collision);
    e.boolean("terminate_out_of_bounds", p.terminate_out_of_bounds);
    e.num("parallax_hold_s", p.parallax_hold_s);
    e.integer("proximity_sectors", p.proximity_sectors);
    e.num("proximity_range", p.proximity_range);
  });
  v.section("cameras", [&](Visitor& c) {
    describe(c, p.cameras);
    c.enumeration("source", p.camera_source,
                  {env::CameraSource::geometric, env::CameraSource::rendered}, env::to_string);
    c.section("detector", [&](Visitor& d) { describe(d, p.detector); });
    c.section("match",
              [&](Visitor& m) { m.num("epipolar_tolerance_px", p.match.epipolar_tolerance_px); });
    c.enumeration("parallax_model", p.parallax_model,
                  {perception::ParallaxModel::points, perception::ParallaxModel::shapes},
                  perception::to_string);
    c.section("shape_fit", [&](Visitor& f) {
      f.num("sphere_residual_px", p.shape_fit.sphere_residual_px);
      f.integer("min_edges", p.shape_fit.min_edges);
      f.num("min_overlap", p.shape_fit.min_overlap);
    });
    c.integer("threads", p.camera_threads);
  });
  v.section("sonar", [&](Visitor& s) { describe(s, p.sonar); });
  v.section("surface_grid", [&](Visitor& s) { describe(s, p.surface); });
  v.section("predictor", [&](Visitor& s) { describe(s, p.predictor); });
  v.section("survey", [&](Visitor& s) { describe(s, p.survey); });
  v.section("reward", [&](Visitor& r) { describe(r, p.reward); });
}

}  // namespace auvplan::io::detail
