// auvplan replay: re-run a recorded episode from its CSV and metadata, check
// that it reproduces, and optionally draw it (the Fig. 9 panels, a video).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "auvplan/runs/replay_run.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string episode, meta, png, video;
  double tolerance = 1e-9;
};

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// Why the replay differs from the recording, for the one line on stderr.
std::string divergence(const env::ReplayResult& r, std::size_t recorded_rows, double tolerance) {
  if (r.worst_column == "rows")
    return "the replay has " + std::to_string(r.log.rows.size()) + " rows (ended by " +
           (r.end == env::EpisodeEnd::running ? std::string("the last action") : to_string(r.end)) +
           "), the recording " + std::to_string(recorded_rows);
  if (r.max_deviation <= tolerance)
    return "the episodes end differently (column end of the last row)";
  std::string s = "largest deviation " + num(r.max_deviation) + " in " + r.worst_column +
                  " at row " + std::to_string(r.worst_row) + " (tolerance " + num(tolerance) + ")";
  if (r.first_row_over >= 0 &&
      (r.first_row_over != r.worst_row || r.first_column_over != r.worst_column))
    s += "; it first exceeds the tolerance in " + r.first_column_over + " at row " +
         std::to_string(r.first_row_over);
  return s;
}

int run_replay(const ReplayArgs& a) {
  // Check the flags before loading, running or writing anything.
  if (!(a.tolerance >= 0.0))
    throw ConfigError("--tolerance: must be >= 0, got " + num(a.tolerance));
  if (!a.video.empty() && lower_extension(a.video) != ".mp4" && lower_extension(a.video) != ".avi")
    throw ConfigError("--video: '" + a.video + "' has extension '" + lower_extension(a.video) +
                      "'; expected .mp4 or .avi");
  const runs::ReplayRun run = runs::replay_recording(a.episode, a.meta, a.tolerance);
  const env::ReplayResult& r = run.result;
  if (!r.reproduces) {
    std::cerr << "auvplan replay: " << a.episode
              << ": does not reproduce: " << divergence(r, run.recorded_rows, a.tolerance) << '\n';
    return kExitFailure;
  }
  std::string wrote;
  for (const std::string& f :
       runs::write_replay_figures(run, fs::path(a.episode).stem().string(), a.png, a.video))
    wrote += (wrote.empty() ? "; wrote " : " and ") + f;

  const std::string why = r.end == env::EpisodeEnd::running ? "the last action" : to_string(r.end);
  std::cout << "replay: " << r.steps << " steps, ended by " << why << "; largest deviation "
            << num(r.max_deviation);
  if (r.worst_row >= 0) std::cout << " (" << r.worst_column << ", row " << r.worst_row << ")";
  std::cout << "; reproduces" << wrote << '\n';
  return kExitOk;
}

}  // namespace

Command add_replay(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "replay", "Re-run a recorded episode, check that it reproduces, and draw it");
  auto a = std::make_shared<ReplayArgs>();
  app->add_option("--episode", a->episode, "Episode CSV written by simulate or evaluate")
      ->required();
  app->add_option("--meta", a->meta,
                  "Its metadata (default: the CSV's name with .meta.yaml for .csv)");
  app->add_option("--png", a->png,
                  "Write the Fig. 9 panels of the episode to this PNG (when it reproduces)");
  app->add_option("--video", a->video,
                  "Write a video of the episode, .mp4 or .avi (when it reproduces)");
  app->add_option("--tolerance", a->tolerance,
                  "Largest deviation allowed in any logged value (default 1e-9)");
  return {app, [a]() { return run_replay(*a); }};
}

}  // namespace auvplan::cli
