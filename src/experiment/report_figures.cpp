// The report's figures and write_report.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "auvplan/env/episode_schema.hpp"
#include "auvplan/experiment/report.hpp"
#include "auvplan/experiment/runner.hpp"
#include "auvplan/experiment/schedule.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/evaluation_files.hpp"
#include "auvplan/viz/episode_adapter.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/scene_adapter.hpp"

namespace auvplan::experiment {

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using viz::svg_twin;
using viz::write_figure;

std::string first_episode(const std::string& run_folder) {
  return (fs::path(run_folder) / "eval" / (runs::evaluation_episode_stem(0) + ".csv")).string();
}

/// A column of the training log (runs::train_log_header()), empty when absent.
std::vector<double> column(const Table& t, const std::string& name) {
  const int c = t.column(name);
  std::vector<double> out;
  if (c < 0) return out;
  for (const auto& row : t.rows) out.push_back(row[static_cast<std::size_t>(c)]);
  return out;
}

/// The scene a scenario's trajectories are drawn over: its file, or for generated
/// water the scenario of the first run's first evaluation episode.
std::optional<viz::SceneView> scene_of(const ExperimentConfig& exp, std::size_t scenario,
                                       const std::string& out_dir) {
  const ScenarioSpec& s = exp.scenarios[scenario];
  if (!s.file.empty()) {
    const io::ScenarioFile f = io::load_scenario(s.file);
    return viz::scene_view(f.scenario, f.buoy_names);
  }
  const std::string csv = first_episode(run_dir(out_dir, exp, {0, scenario, exp.seeds.front()}));
  if (!fs::exists(io::episode_meta_path(csv))) return std::nullopt;
  const io::EpisodeMeta meta = io::load_episode_meta(io::episode_meta_path(csv));
  const io::ScenarioFile f = io::parse_scenario(meta.scenario_yaml, csv + " (scenario)");
  return viz::scene_view(f.scenario, f.buoy_names);
}

/// One path per method: every seed's first evaluation episode, joined by gaps.
viz::PathView method_path(const ExperimentConfig& exp, std::size_t method, std::size_t scenario,
                          const std::string& out_dir) {
  viz::PathView p;
  p.name = exp.methods[method].label;
  p.color_index = static_cast<int>(method);
  for (std::uint64_t seed : exp.seeds) {
    const std::string csv = first_episode(run_dir(out_dir, exp, {method, scenario, seed}));
    if (!fs::exists(csv)) continue;
    const Table t = io::read_csv(csv, true, true);
    if (!p.x.empty()) p.x.push_back(kNaN), p.y.push_back(kNaN);
    const env::EpisodeTableView episode(t);
    const auto column_or_empty = [&](env::EpisodeColumn c) {
      return episode.columns().has(c) ? episode.column(c) : std::vector<double>{};
    };
    const std::vector<double> x = column_or_empty(env::EpisodeColumn::x);
    const std::vector<double> y = column_or_empty(env::EpisodeColumn::y);
    p.x.insert(p.x.end(), x.begin(), x.end());
    p.y.insert(p.y.end(), y.begin(), y.end());
  }
  return p;
}

bool write_trajectories(const ExperimentConfig& exp, std::size_t scenario,
                        const std::string& out_dir, const std::string& png) {
  const std::optional<viz::SceneView> scene = scene_of(exp, scenario, out_dir);
  if (!scene) return false;
  std::vector<viz::PathView> paths;
  for (std::size_t m = 0; m < exp.methods.size(); ++m) {
    viz::PathView p = method_path(exp, m, scenario, out_dir);
    if (!p.x.empty()) paths.push_back(std::move(p));
  }
  viz::SceneTopOptions opt;
  opt.title =
      exp.title + ": " + exp.scenarios[scenario].name + ", first evaluation episode of each seed";
  write_figure(png, viz::render_scene_top(*scene, nullptr, paths, opt));
  return true;
}

/// Fig. 9's panels (trajectory, side view, state against time, SNR per buoy with the
/// threshold, clearance per obstacle, tau) for the first evaluation episode of the
/// method's first seed. Returns false when that episode was not kept.
bool write_episode_page(const ExperimentConfig& exp, std::size_t method, std::size_t scenario,
                        const std::string& out_dir, const std::string& png) {
  const std::optional<viz::SceneView> scene = scene_of(exp, scenario, out_dir);
  const std::string csv =
      first_episode(run_dir(out_dir, exp, {method, scenario, exp.seeds.front()}));
  if (!scene || !fs::exists(csv)) return false;
  viz::EpisodeViewOptions view;
  view.snr_threshold_db = method_config(exp, exp.methods[method]).env.reward.snr_threshold_db;
  view.name = exp.methods[method].label + ", seed " + std::to_string(exp.seeds.front());
  viz::EpisodeOptions opt;
  opt.title = exp.title + ": " + view.name + ", evaluation episode 0";
  write_figure(png,
               viz::render_episode(*scene, viz::episode_view(io::read_csv(csv, true, true), view),
                                   nullptr, opt));
  return true;
}

/// Each seed's curve of a train-log column: the smoothed return of every episode, or the
/// validation score at the episodes that were validated (NaN rows dropped).
struct SeedCurve {
  std::vector<double> x, y;
};

SeedCurve seed_curve(const Table& t, const std::string& name) {
  SeedCurve c;
  const std::vector<double> episode = column(t, "episode"), y = column(t, name);
  if (name != "return") {
    for (std::size_t i = 0; i < y.size(); ++i)
      if (!std::isnan(y[i])) c.x.push_back(episode[i] + 1.0), c.y.push_back(y[i]);
    return c;
  }
  const int window = std::clamp(static_cast<int>(y.size()) / 20, 1, 50);
  c.y = viz::moving_average(y, window);
  for (double e : episode) c.x.push_back(e + 1.0);
  return c;
}

/// Mean over seeds of each seed's curve of `name`, with the min-max band.
viz::Series learning_series(const ExperimentConfig& exp, std::size_t method, std::size_t scenario,
                            const std::string& out_dir, const std::string& name) {
  std::vector<SeedCurve> curves;
  for (std::uint64_t seed : exp.seeds) {
    const std::string log =
        (fs::path(run_dir(out_dir, exp, {method, scenario, seed})) / "train_log.csv").string();
    if (!fs::exists(log)) continue;
    SeedCurve c = seed_curve(io::read_csv(log, true, true), name);
    if (!c.y.empty()) curves.push_back(std::move(c));
  }
  viz::Series s;
  s.name = exp.methods[method].label;
  if (curves.empty()) return s;
  std::size_t n = curves.front().x.size();
  for (const auto& c : curves) n = std::min(n, c.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& c : curves)
      sum += c.y[i], lo = std::min(lo, c.y[i]), hi = std::max(hi, c.y[i]);
    s.x.push_back(curves.front().x[i]);
    s.y.push_back(sum / static_cast<double>(curves.size()));
    s.band_lo.push_back(lo);
    s.band_hi.push_back(hi);
  }
  return s;
}

/// The learning curves (smoothed return), or with `validation` the validation scores.
/// False (nothing written) when no run has the column's values.
bool write_learning_curves(const ExperimentConfig& exp, std::size_t scenario,
                           const std::string& out_dir, const std::string& png, bool validation) {
  std::vector<viz::Series> series;
  bool any = false;
  for (std::size_t m = 0; m < exp.methods.size(); ++m) {
    series.push_back(
        learning_series(exp, m, scenario, out_dir, validation ? "val_success" : "return"));
    any = any || !series.back().x.empty();
  }
  if (!any) return false;
  viz::LearningCurveOptions opt;
  // The scenario, not the experiment's title: with it the title would not fit the width.
  opt.width = 1280;
  opt.title = exp.scenarios[scenario].name +
              (validation ? ": validation success (target, no contact)" : ": smoothed return") +
              ", mean and min-max over " + std::to_string(exp.seeds.size()) + " seed(s)";
  if (validation) opt.y_title = "validation success (fraction of episodes)";
  write_figure(png, viz::render_learning_curve(series, opt));
  return true;
}

viz::Figure bar_chart(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                      const std::string& key, const std::string& title) {
  std::vector<std::string> categories;
  for (const ScenarioSpec& s : exp.scenarios) categories.push_back(s.name);
  std::vector<viz::BarSeries> series;
  for (const MethodSpec& m : exp.methods) {
    viz::BarSeries b;
    b.name = m.label;
    for (const ScenarioSpec& s : exp.scenarios) {
      const SeedStats st = seed_stats(seed_values(results, m.name, s.name, key));
      b.values.push_back(st.mean);
      b.errors.push_back(std::isfinite(st.std) ? st.std : 0.0);
    }
    series.push_back(std::move(b));
  }
  viz::BarOptions opt;
  opt.width = 800;
  opt.height = 520;
  opt.y_title = title;
  return viz::render_bars(title + " (mean +- std over seeds)", categories, series, opt);
}

/// Images of equal size side by side, `cols` per row, white where none is.
Image tile(const std::vector<Image>& images, int cols) {
  const int w = images.front().width, h = images.front().height;
  const int rows = (static_cast<int>(images.size()) + cols - 1) / cols;
  Image out{w * cols, h * rows,
            std::vector<std::uint8_t>(static_cast<std::size_t>(3 * w * cols * h * rows), 255)};
  for (std::size_t i = 0; i < images.size(); ++i) {
    const int ox = static_cast<int>(i) % cols * w, oy = static_cast<int>(i) / cols * h;
    for (int y = 0; y < h; ++y)
      std::copy_n(images[i].bgr.begin() + 3 * y * w, 3 * w,
                  out.bgr.begin() + 3 * ((oy + y) * out.width + ox));
  }
  return out;
}

}  // namespace

std::vector<std::string> write_report(const ExperimentConfig& exp,
                                      const std::vector<RunResult>& results,
                                      const std::string& out_dir, const std::string& report_dir) {
  io::make_directories(report_dir);
  const fs::path d(report_dir);
  std::vector<std::string> files = {(d / "results.csv").string(), (d / "summary.md").string()};
  io::write_file_atomic(files[0], results_csv(results));
  io::write_file_atomic(files[1], summary_markdown(exp, results));
  for (std::size_t s = 0; s < exp.scenarios.size(); ++s) {
    const auto written = [&](const std::string& png, bool ok) {
      if (!ok) return;
      files.push_back(png);
      files.push_back(svg_twin(png));
    };
    const std::string traj = (d / ("trajectories_" + exp.scenarios[s].name + ".png")).string();
    written(traj, write_trajectories(exp, s, out_dir, traj));
    const std::string curves = (d / ("learning_curves_" + exp.scenarios[s].name + ".png")).string();
    written(curves, write_learning_curves(exp, s, out_dir, curves, false));
    const std::string val = (d / ("validation_curves_" + exp.scenarios[s].name + ".png")).string();
    written(val, write_learning_curves(exp, s, out_dir, val, true));
    for (std::size_t m = 0; m < exp.methods.size(); ++m) {
      const std::string page =
          (d / ("episode_" + exp.methods[m].name + "_" + exp.scenarios[s].name + ".png")).string();
      written(page, write_episode_page(exp, m, s, out_dir, page));
    }
  }
  const std::vector<viz::Figure> bars = {
      bar_chart(exp, results, "path_length_m_mean", "path length [m]"),
      bar_chart(exp, results, "steps_mean", "steps"),
      bar_chart(exp, results, "energy_mean", "energy E_total"),
      bar_chart(exp, results, "compute_us_per_step", "training time per step [us]")};
  std::vector<Image> images;
  std::vector<std::string> documents;
  for (const viz::Figure& f : bars) {
    images.push_back(f.image);
    documents.push_back(f.svg);
  }
  files.push_back((d / "bars.png").string());
  viz::write_png(files.back(), tile(images, 2));
  files.push_back((d / "bars.svg").string());
  io::write_file_atomic(files.back(),
                        viz::tile_svg(documents, images.front().width, images.front().height, 2));
  return files;
}

}  // namespace auvplan::experiment
