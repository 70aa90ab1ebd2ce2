// auvplan sensor-sweep: Fig. 10(e)-(h), the parallax and the sonar range of one obstacle
// ahead against its distance, for vehicles of several widths (cameras at the hull's sides).

#include <cmath>
#include <iostream>

#include "auvplan/eval/sensor_sweep.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/viz/figures.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct SweepArgs {
  std::string config, out;
  std::vector<double> widths = {1.0, 2.0};
  double radius = 0.5, from = 0.5, to = 5.0;
  int samples = 46;
};

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

Table sweep_table(const std::vector<eval::SensorReadingRow>& rows) {
  Table t;
  t.header = {"width_m", "distance_m", "theta_h_deg", "theta_v_deg", "sonar_range_m"};
  for (const eval::SensorReadingRow& r : rows)
    t.rows.push_back({r.width, r.distance, r.theta_h * kDegreesPerRadian,
                      r.theta_v * kDegreesPerRadian, r.sonar_range});
  return t;
}

// One line per width of the chosen reading against distance.
std::vector<viz::Series> series_of(const std::vector<eval::SensorReadingRow>& rows,
                                   const std::vector<double>& widths, bool parallax) {
  std::vector<viz::Series> out;
  for (double w : widths) {
    viz::Series s;
    std::ostringstream name;
    name << (parallax ? "parallax theta_H, " : "sonar, ") << w << " m wide";
    s.name = name.str();
    for (const eval::SensorReadingRow& r : rows)
      if (r.width == w) {
        s.x.push_back(r.distance);
        s.y.push_back(parallax ? r.theta_h * kDegreesPerRadian : r.sonar_range);
      }
    out.push_back(std::move(s));
  }
  return out;
}

int run_sweep(const SweepArgs& a) {
  io::RunConfig config;
  if (!a.config.empty()) config = io::load_config(a.config);
  eval::SensorSweepParams p;
  p.cameras = config.env.cameras;
  p.sonar = config.env.sonar;
  p.surface = config.env.surface;
  p.widths = a.widths;
  p.obstacle_radius = a.radius;
  p.distance_min = a.from;
  p.distance_max = a.to;
  p.samples = a.samples;
  const std::vector<eval::SensorReadingRow> rows = eval::sensor_sweep(p);

  io::make_directories(a.out);
  io::write_csv(a.out + "/sensor_sweep.csv", sweep_table(rows));
  viz::LearningCurveOptions o;
  o.x_title = "distance from the cameras to the obstacle [m]";
  o.title = "Fig. 10(g)-(h): parallax of a sphere ahead grows with the vehicle's width";
  o.y_title = "theta_H [deg]";
  viz::write_figure(a.out + "/parallax_vs_distance.png",
                    viz::render_learning_curve(series_of(rows, a.widths, true), o));
  o.title = "Fig. 10(e)-(f): the sonar reads the same for every width";
  o.y_title = "sonar range [m]";
  viz::write_figure(a.out + "/sonar_vs_distance.png",
                    viz::render_learning_curve(series_of(rows, a.widths, false), o));
  std::cout << "sensor-sweep: " << rows.size() << " readings (" << a.widths.size() << " widths x "
            << a.samples << " distances); wrote " << a.out
            << "/sensor_sweep.csv, parallax_vs_distance.png/.svg and sonar_vs_distance.png/.svg\n";
  return kExitOk;
}

}  // namespace

Command add_sensor_sweep(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "sensor-sweep",
      "Fig. 10(e)-(h): parallax and sonar range of a sphere ahead against distance, per "
      "vehicle width (the horizontal cameras at the hull's sides)");
  auto a = std::make_shared<SweepArgs>();
  app->add_option("--out", a->out, "Output folder")->required();
  app->add_option("--config", a->config, "Config YAML (cameras, sonar, surface grid)");
  app->add_option("--widths", a->widths, "Vehicle widths = horizontal baselines, m (1-16)")
      ->delimiter(',')
      ->capture_default_str();
  app->add_option("--radius", a->radius, "Sphere radius, m")->capture_default_str();
  app->add_option("--from", a->from, "Nearest distance, m")->capture_default_str();
  app->add_option("--to", a->to, "Farthest distance, m")->capture_default_str();
  app->add_option("--samples", a->samples, "Distances (2-10000)")->capture_default_str();
  return {app, [a]() { return run_sweep(*a); }};
}

}  // namespace auvplan::cli
