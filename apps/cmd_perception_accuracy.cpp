// auvplan perception-accuracy: how well the detector finds and measures what the renderer
// draws (perception/accuracy.hpp), over random poses of a scenario or of generated scenes, at
// one or more turbidities (the water's attenuation scaled), as a table and a CSV.

#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "auvplan/core/table.hpp"
#include "auvplan/eval/statistics.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/perception/accuracy.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/world/scenario_generator.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "command.hpp"
#include "parallax_model_flag.hpp"

namespace auvplan::cli {

namespace {

struct AccuracyArgs {
  std::string scenario, generator, config, out;
  int poses = 1000;
  int scenes = 50;
  std::vector<double> scales = {1.0};
  std::uint64_t seed = 1;
  bool range_test = true;
  std::string segmentation = "detector";
  std::optional<std::string> model;  // unset: the config's cameras.parallax_model
};

/// The config's detector and matcher (env::EnvParams::detector, match), as the environment's
/// rendered source uses them.
perception::AccuracyParams params(const AccuracyArgs& a, const env::EnvParams& env) {
  perception::AccuracyParams p;
  p.detector = env.detector;
  p.match = env.match;
  p.range_test = a.range_test;
  p.model = env.parallax_model;
  p.shape_fit = env.shape_fit;
  apply_parallax_model_flag(a.model, p.model);
  p.segmentation = a.segmentation == "labels" ? perception::Segmentation::labels
                                              : perception::Segmentation::detector;
  return p;
}

/// The poses spread over `scenes` scenes drawn from the generator (seeded per scene).
perception::AccuracySummary measure_generated(const perception::Renderer& renderer,
                                              const io::GeneratedScenarios& g,
                                              const env::EnvParams& env, const AccuracyArgs& a) {
  perception::AccuracySummary total;
  for (int s = 0; s < a.scenes; ++s) {
    const int poses = a.poses * (s + 1) / a.scenes - a.poses * s / a.scenes;
    if (poses == 0) continue;
    const std::uint64_t seed = Rng::derived(a.seed, static_cast<std::uint64_t>(s)).next_u64();
    const world::ScenarioParams scene = world::generate_scenario(g.params, seed);
    total.add(perception::measure_accuracy(renderer, scene,
                                           world::surface_points(scene.obstacles, env.surface),
                                           poses, seed, params(a, env)));
  }
  return total;
}

/// Sample count, median and 95th percentile of absolute errors (deg).
struct ErrorStats {
  std::size_t samples = 0;
  double median = 0.0, p95 = 0.0;
};

ErrorStats error_stats(const std::vector<double>& errors_deg) {
  return {errors_deg.size(), eval::nearest_rank_quantile(errors_deg, 0.5),
          eval::nearest_rank_quantile(errors_deg, 0.95)};
}

/// The (18) sums' differences per pose (detected less geometric, deg): their mean, and the
/// median and 95th percentile of their size.
struct SumStats {
  double mean = 0.0;
  ErrorStats size;
};

SumStats sum_stats(const std::vector<double>& differences_deg) {
  std::vector<double> sizes(differences_deg.size());
  double total = 0.0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    total += differences_deg[i];
    sizes[i] = std::abs(differences_deg[i]);
  }
  return {sizes.empty() ? 0.0 : total / static_cast<double>(sizes.size()), error_stats(sizes)};
}

/// What one attenuation scale measured, in the CSV's column order.
struct ScaleSummary {
  double scale;
  const perception::AccuracySummary& s;
  ErrorStats h, v, window_h, window_v, whole_h, whole_v, shown_h, shown_v, hidden_h, hidden_v;
  SumStats sum_h, sum_v;

  ScaleSummary(double scale_, const perception::AccuracySummary& summary)
      : scale(scale_),
        s(summary),
        h(error_stats(summary.error_h_deg)),
        v(error_stats(summary.error_v_deg)),
        window_h(error_stats(summary.window_error_h_deg)),
        window_v(error_stats(summary.window_error_v_deg)),
        whole_h(error_stats(summary.whole_window_error_h_deg)),
        whole_v(error_stats(summary.whole_window_error_v_deg)),
        shown_h(error_stats(summary.shown_window_error_h_deg)),
        shown_v(error_stats(summary.shown_window_error_v_deg)),
        hidden_h(error_stats(summary.hidden_gap_h_deg)),
        hidden_v(error_stats(summary.hidden_gap_v_deg)),
        sum_h(sum_stats(summary.sum_difference_h_deg)),
        sum_v(sum_stats(summary.sum_difference_v_deg)) {}

  std::vector<double> row() const {
    std::vector<double> r = {scale,
                             static_cast<double>(s.poses),
                             static_cast<double>(s.solids.visible),
                             static_cast<double>(s.solids.found),
                             s.solids.rate(),
                             s.false_picture_rate(),
                             static_cast<double>(s.mismatched)};
    for (int n : s.solids.missed) r.push_back(static_cast<double>(n));
    r.push_back(static_cast<double>(s.solids.split));
    for (const ErrorStats& e : {h, v, window_h, window_v, whole_h, whole_v})
      r.insert(r.end(), {static_cast<double>(e.samples), e.median, e.p95});
    r.insert(r.end(), {static_cast<double>(s.unmatched_h), static_cast<double>(s.unmatched_v)});
    for (const SumStats& e : {sum_h, sum_v}) r.insert(r.end(), {e.mean, e.size.median, e.size.p95});
    r.insert(r.end(), {static_cast<double>(s.shapes.visible), static_cast<double>(s.shapes.found),
                       s.shapes.rate()});
    for (int n : s.shapes.missed) r.push_back(static_cast<double>(n));
    r.push_back(static_cast<double>(s.shapes.split));
    for (const ErrorStats& e : {shown_h, shown_v, hidden_h, hidden_v})
      r.insert(r.end(), {static_cast<double>(e.samples), e.median, e.p95});
    for (std::size_t k = 0; k < 2; ++k)
      r.insert(r.end(),
               {static_cast<double>(s.fitted_right[k]), static_cast<double>(s.fitted_wrong[k]),
                static_cast<double>(s.unfitted[k])});
    return r;
  }
};

void print_summary(const ScaleSummary& m) {
  const perception::AccuracySummary& s = m.s;
  std::cout << std::fixed << std::setprecision(3) << "attenuation x" << m.scale << ": " << s.poses
            << " poses, " << s.solids.visible << " solids visible (>= 50 px) in " << s.pictures
            << " pictures, found " << s.solids.rate() * 100
            << "% (by obstacle: " << s.shapes.visible << " visible, found " << s.shapes.rate() * 100
            << "%, merged into another " << s.shapes.missed_by(perception::MissCause::merged)
            << "), pictures with a false detection " << s.false_picture_rate() * 100
            << "%, mismatched pairs " << s.mismatched << "; missed: merged into another solid "
            << s.solids.missed_by(perception::MissCause::merged) << ", in a false blob "
            << s.solids.missed_by(perception::MissCause::in_false_blob) << ", unsegmented "
            << s.solids.missed_by(perception::MissCause::unsegmented) << ", filling the picture "
            << s.solids.missed_by(perception::MissCause::fills_picture)
            << "; shown by two or more blobs " << s.solids.split << "; |theta_H error| median "
            << m.h.median << " deg, p95 " << m.h.p95 << " deg (" << m.h.samples
            << "); |theta_V error| median " << m.v.median << " deg, p95 " << m.v.p95 << " deg ("
            << m.v.samples << "); inside the window theta_H " << m.window_h.median << " / "
            << m.window_h.p95 << " deg (" << m.window_h.samples << "), theta_V "
            << m.window_v.median << " / " << m.window_v.p95 << " deg (" << m.window_v.samples
            << "); of obstacles both pictures show whole theta_H " << m.whole_h.median << " / "
            << m.whole_h.p95 << " deg (" << m.whole_h.samples << "), theta_V " << m.whole_v.median
            << " / " << m.whole_v.p95 << " deg (" << m.whole_v.samples
            << "); against the points both pictures show theta_H " << m.shown_h.median << " / "
            << m.shown_h.p95 << " deg (" << m.shown_h.samples << "), theta_V " << m.shown_v.median
            << " / " << m.shown_v.p95 << " deg (" << m.shown_v.samples
            << "), the geometric value's own gap to those points theta_H " << m.hidden_h.median
            << " / " << m.hidden_h.p95 << " deg, theta_V " << m.hidden_v.median << " / "
            << m.hidden_v.p95 << " deg; obstacles in view no match measured: A/B " << s.unmatched_h
            << ", C/D " << s.unmatched_v
            << "; eq. (18)'s sums per pose, detected less geometric: A/B mean " << m.sum_h.mean
            << " deg, size median " << m.sum_h.size.median << " / p95 " << m.sum_h.size.p95
            << " deg, C/D mean " << m.sum_v.mean << ", " << m.sum_v.size.median << " / "
            << m.sum_v.size.p95 << " deg\n";
}

/// One attenuation scale's point of the figures.
struct ScalePoint {
  double scale, found_pct;
  ErrorStats window_h, window_v;
};

/// Issue 15's figure of detection and error against the water's turbidity: the share of the
/// visible obstacles found, and the window's median and 95th percentile errors, against the
/// attenuation scale, as `<stem>_detection` and `<stem>_error` (PNG and SVG).
void write_attenuation_figures(const std::string& stem, const std::vector<ScalePoint>& points) {
  viz::Series found{"visible solids found", {}, {}, {}, {}};
  std::array<viz::Series, 4> errors = {viz::Series{"theta_H, median", {}, {}, {}, {}},
                                       viz::Series{"theta_H, 95th percentile", {}, {}, {}, {}},
                                       viz::Series{"theta_V, median", {}, {}, {}, {}},
                                       viz::Series{"theta_V, 95th percentile", {}, {}, {}, {}}};
  for (const ScalePoint& p : points) {
    found.x.push_back(p.scale);
    found.y.push_back(p.found_pct);
    const std::array<double, 4> y = {p.window_h.median, p.window_h.p95, p.window_v.median,
                                     p.window_v.p95};
    for (std::size_t k = 0; k < errors.size(); ++k) {
      errors[k].x.push_back(p.scale);
      errors[k].y.push_back(y[k]);
    }
  }
  viz::LearningCurveOptions o;
  o.x_title = "attenuation, times the water's";
  o.title = "Detection against turbidity (target: 98%)";
  o.y_title = "found [% of the solids covering >= 50 px]";
  viz::write_figure(stem + "_detection.png", viz::render_learning_curve({found}, o));
  o.title = "Parallax error inside Corollary 2's window (targets: 0.5 and 2 deg)";
  o.y_title = "|theta error| [deg]";
  viz::write_figure(stem + "_error.png",
                    viz::render_learning_curve({errors.begin(), errors.end()}, o));
}

int run_accuracy(const AccuracyArgs& a) {
  if (a.scenario.empty() == a.generator.empty())
    throw ConfigError(
        "perception-accuracy: give exactly one of --scenario FILE and --generator CONFIG");
  const io::RunConfig config = a.config.empty() ? io::RunConfig() : io::load_config(a.config);
  std::optional<io::ScenarioFile> scenario;
  std::optional<io::GeneratedScenarios> generator;
  if (!a.scenario.empty()) {
    scenario = io::load_scenario(a.scenario);
  } else {
    const io::RunConfig g = io::load_config(a.generator);
    if (!g.generator)
      throw ConfigError(a.generator + ": generator: missing; expected a generator section");
    generator = g.generator;
  }
  const perception::WaterParams base =
      scenario && scenario->water ? *scenario->water : perception::WaterParams{};
  Table table;
  table.header = {"attenuation_scale",
                  "poses",
                  "visible",
                  "found",
                  "detection_rate",
                  "false_picture_rate",
                  "mismatched",
                  "missed_merged",
                  "missed_in_false_blob",
                  "missed_unsegmented",
                  "missed_fills_picture",
                  "split",
                  "samples_h",
                  "median_error_h_deg",
                  "p95_error_h_deg",
                  "samples_v",
                  "median_error_v_deg",
                  "p95_error_v_deg",
                  "samples_window_h",
                  "median_window_error_h_deg",
                  "p95_window_error_h_deg",
                  "samples_window_v",
                  "median_window_error_v_deg",
                  "p95_window_error_v_deg",
                  "samples_whole_window_h",
                  "median_whole_window_error_h_deg",
                  "p95_whole_window_error_h_deg",
                  "samples_whole_window_v",
                  "median_whole_window_error_v_deg",
                  "p95_whole_window_error_v_deg",
                  "unmatched_h",
                  "unmatched_v",
                  "mean_sum_difference_h_deg",
                  "median_sum_error_h_deg",
                  "p95_sum_error_h_deg",
                  "mean_sum_difference_v_deg",
                  "median_sum_error_v_deg",
                  "p95_sum_error_v_deg",
                  "shapes_visible",
                  "shapes_found",
                  "shape_detection_rate",
                  "shapes_missed_merged",
                  "shapes_missed_in_false_blob",
                  "shapes_missed_unsegmented",
                  "shapes_missed_fills_picture",
                  "shapes_split",
                  "samples_shown_window_h",
                  "median_shown_window_error_h_deg",
                  "p95_shown_window_error_h_deg",
                  "samples_shown_window_v",
                  "median_shown_window_error_v_deg",
                  "p95_shown_window_error_v_deg",
                  "samples_hidden_gap_h",
                  "median_hidden_gap_h_deg",
                  "p95_hidden_gap_h_deg",
                  "samples_hidden_gap_v",
                  "median_hidden_gap_v_deg",
                  "p95_hidden_gap_v_deg",
                  "fitted_right_kind_h",
                  "fitted_wrong_kind_h",
                  "unfitted_h",
                  "fitted_right_kind_v",
                  "fitted_wrong_kind_v",
                  "unfitted_v"};
  std::vector<ScalePoint> points;
  for (double scale : a.scales) {
    perception::WaterParams water = base;
    water.attenuation *= scale;
    const perception::Renderer renderer(vision::StereoRig(config.env.cameras), water);
    const perception::AccuracySummary s =
        scenario ? perception::measure_accuracy(
                       renderer, scenario->scenario,
                       world::surface_points(scenario->scenario.obstacles, config.env.surface),
                       a.poses, a.seed, params(a, config.env))
                 : measure_generated(renderer, *generator, config.env, a);
    const ScaleSummary m(scale, s);
    table.rows.push_back(m.row());
    print_summary(m);
    points.push_back({scale, 100.0 * s.solids.rate(), m.window_h, m.window_v});
  }
  if (!a.out.empty()) {
    io::make_parent_directories(a.out);
    io::write_csv(a.out, table);
    std::cout << "perception-accuracy: wrote " << a.out << '\n';
    if (points.size() > 1) {
      const bool csv = a.out.size() > 4 && a.out.compare(a.out.size() - 4, 4, ".csv") == 0;
      const std::string stem = csv ? a.out.substr(0, a.out.size() - 4) : a.out;
      write_attenuation_figures(stem, points);
      std::cout << "perception-accuracy: wrote " << stem << "_detection.png/.svg and " << stem
                << "_error.png/.svg\n";
    }
  }
  return kExitOk;
}

}  // namespace

Command add_perception_accuracy(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "perception-accuracy",
      "Detection rate and parallax error of the picture pipeline over random poses");
  auto a = std::make_shared<AccuracyArgs>();
  app->add_option("--scenario", a->scenario, "Scenario YAML file (its `water` section, if any)");
  app->add_option("--generator", a->generator,
                  "Config YAML with a generator section: poses spread over generated scenes");
  app->add_option("--scenes", a->scenes, "Generated scenes (with --generator; default 50)")
      ->check(CLI::Range(1, 100000));
  app->add_option("--poses", a->poses, "Random poses (default 1000)")
      ->check(CLI::Range(1, perception::kMaxAccuracyPoses));
  app->add_option("--attenuation-scale", a->scales,
                  "Factors on the water's attenuation, one measurement each (default 1)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 100.0));
  app->add_option("--config", a->config,
                  "Config YAML whose cameras (rig, detector, match) and surface grid to use");
  app->add_flag("!--no-range-test", a->range_test,
                "Score the matcher's parallax as it is, without the rendered source's test that "
                "a match's nearest point is within Upsilon");
  app->add_option("--segmentation", a->segmentation,
                  "detector (default) or labels: blobs from the renderer's labels, one per "
                  "obstacle, to score the matcher on perfect segmentation")
      ->check(CLI::IsMember({"detector", "labels"}));
  add_parallax_model_flag(*app, a->model);
  app->add_option("--seed", a->seed, "Seed of the poses and the sensor noise (default 1)");
  app->add_option("--out", a->out,
                  "CSV file for the table (one row per attenuation scale); with several scales "
                  "also STEM_detection and STEM_error .png/.svg, STEM the file less .csv");
  return {app, [a]() { return run_accuracy(*a); }};
}

}  // namespace auvplan::cli
