#include "auvplan/eval/sensor_sweep.hpp"

#include "auvplan/core/validate.hpp"
#include "auvplan/vision/parallax.hpp"

namespace auvplan::eval {

namespace {

constexpr std::size_t kMaxWidths = 16;
constexpr int kMaxSamples = 10000;

vision::StereoRigParams rig_of_width(const SensorSweepParams& p, double width) {
  vision::StereoRigParams rig = p.cameras;
  rig.baseline_h = width;
  return rig;
}

}  // namespace

Issues validate(const SensorSweepParams& p) {
  Issues issues;
  IssueSink s(issues);
  if (p.widths.empty() || p.widths.size() > kMaxWidths)
    s.add("widths", "expected 1 to " + std::to_string(kMaxWidths) + " widths, got " +
                        std::to_string(p.widths.size()));
  for (std::size_t i = 0; i < p.widths.size(); ++i) {
    s.positive("widths[" + std::to_string(i) + "]", p.widths[i]);
    if (p.widths[i] > 0.0) s.include("cameras", vision::validate(rig_of_width(p, p.widths[i])));
  }
  s.include("sonar", vision::validate(p.sonar));
  s.include("surface", world::validate(p.surface));
  s.positive("obstacle_radius", p.obstacle_radius);
  s.positive("distance_min", p.distance_min);
  if (!(p.distance_max > p.distance_min))
    s.add("distance_max", "must be > distance_min (" + IssueSink::num(p.distance_min) + "), got " +
                              IssueSink::num(p.distance_max));
  if (p.samples < 2 || p.samples > kMaxSamples)
    s.add("samples",
          "expected 2 to " + std::to_string(kMaxSamples) + ", got " + std::to_string(p.samples));
  return issues;
}

std::vector<SensorReadingRow> sensor_sweep(const SensorSweepParams& p) {
  const Issues issues = validate(p);
  if (!issues.empty()) {
    std::vector<LocatedIssue> located;
    for (const Issue& i : issues) located.push_back({"", 0, 0, i.path, i.message});
    throw ConfigError(std::move(located));
  }
  const vision::Sonar sonar(p.sonar);
  const Vec4 eta = Vec4::Zero();
  vision::ParallaxWorkspace ws;
  std::vector<SensorReadingRow> rows;
  rows.reserve(p.widths.size() * static_cast<std::size_t>(p.samples));
  for (double width : p.widths) {
    const vision::StereoRig rig(rig_of_width(p, width));
    for (int i = 0; i < p.samples; ++i) {
      const double d = p.distance_min + (p.distance_max - p.distance_min) * i / (p.samples - 1.0);
      const ObstacleShape sphere = ObstacleShape::sphere(
          Vec3(p.cameras.mount_x + d + p.obstacle_radius, 0.0, 0.0), p.obstacle_radius);
      const Eigen::Matrix3Xd points = world::surface_points(sphere, p.surface);
      vision::ObstacleParallax par;
      vision::compute_parallax(rig, eta, points, ws, par);
      const vision::SonarReading echo = sonar.measure(eta, std::span(&sphere, 1));
      rows.push_back({width, d, par.theta_h, par.theta_v, echo.range});
    }
  }
  return rows;
}

}  // namespace auvplan::eval
