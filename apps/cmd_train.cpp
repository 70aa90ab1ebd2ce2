// auvplan train: DDPG on the environment a config describes, into a run folder.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "auvplan/runs/training_run.hpp"
#include "command.hpp"
#include "progress.hpp"
#include "stop_signals.hpp"

namespace auvplan::cli {

namespace {

struct TrainArgs {
  std::string config, out;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> episodes;
  bool resume = false;
  int print_every = 10;
};

std::string default_out(const std::string& config_path) {
  std::string stem = config_path.substr(config_path.find_last_of('/') + 1);
  if (const auto dot = stem.rfind('.'); dot != std::string::npos) stem.resize(dot);
  return "runs/" + stem;
}

class ProgressPrinter {
 public:
  explicit ProgressPrinter(int every) : tty_(::isatty(STDOUT_FILENO) == 1), every_(every) {}
  void operator()(const runs::TrainProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool periodic =
        (p.stats.episode + 1) % every_ == 0 || now - last_ >= std::chrono::seconds(30);
    if (!tty_ && !periodic) return;
    last_ = now;
    char line[256];
    std::snprintf(line, sizeof line,
                  "episode %lld/%lld  return %9.1f  %-14s success(last %d) %3.0f%%  %6.0f steps/s  "
                  "%6.0f updates/s"
                  "  ETA %s",
                  static_cast<long long>(p.stats.episode + 1),
                  static_cast<long long>(p.max_episodes), p.stats.episode_return,
                  env::to_string(p.episode.end).c_str(), p.success_window, 100.0 * p.success_rate,
                  p.env_steps_per_s, p.updates_per_s, format_duration(p.eta_s).c_str());
    if (tty_)
      std::cout << '\r' << line << "\x1b[K" << std::flush;
    else
      std::cout << line << '\n' << std::flush;
  }
  void finish() const {
    if (tty_) std::cout << '\n';
  }

 private:
  bool tty_;
  int every_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

int run_train(const TrainArgs& a) {
  const StopSignals signals;
  io::RunConfig config = io::load_config(a.config);
  if (a.seed) config.seed = *a.seed;
  if (a.episodes) config.train.max_episodes = *a.episodes;
  std::optional<io::ScenarioFile> scenario;
  if (!config.generator) {
    if (config.scenario_path.empty())
      throw ConfigError(a.config +
                        ": scenario: missing; expected a scenario file or a generator section");
    scenario = io::load_scenario(config.scenario_path);
  }
  const std::string out = a.out.empty() ? default_out(a.config) : a.out;
  runs::TrainingRun run(config, scenario, out);
  ProgressPrinter printer(a.print_every);
  run.set_progress_callback([&](const runs::TrainProgress& p) { printer(p); });

  const runs::TrainOutcome r = run.run(a.resume, &StopSignals::requested());
  printer.finish();

  const auto& res = r.result;
  std::cout << "train: " << res.episodes << " episodes, " << res.env_steps << " env steps, "
            << res.updates << " gradient steps; wrote " << r.paths.log;
  if (r.checkpoint_written) std::cout << ", " << r.paths.checkpoint;
  if (r.policy_written) std::cout << ", " << r.paths.policy;
  std::cout << '\n';
  if (r.best)
    std::cout << "train: best on validation: success " << r.best->success << ", mean return "
              << r.best->mean_return << " (" << r.paths.best_policy << ")\n";
  switch (res.status) {
    case rl::TrainStatus::budget_reached:
      return kExitOk;
    case rl::TrainStatus::stopped:
      std::cout << "train: interrupted; the checkpoint holds everything; continue with the same "
                   "flags and --resume\n";
      return kExitInterrupted;
    case rl::TrainStatus::non_finite:
      std::cerr << "auvplan train: " << res.message << "; the last good checkpoint is "
                << r.paths.checkpoint << '\n';
      return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace

Command add_train(CLI::App& parent) {
  auto* app =
      parent.add_subcommand("train", "Train a DDPG policy on the environment a config describes");
  auto a = std::make_shared<TrainArgs>();
  app->add_option("--config", a->config,
                  "Config YAML (vehicle, sensors, reward, ddpg, train, scenario or generator)")
      ->required();
  app->add_option("--out", a->out, "Run folder (default runs/<config name>)");
  app->add_option("--seed", a->seed, "Master seed; overrides the config's `seed`");
  app->add_option("--episodes", a->episodes, "Episode budget T_m; overrides train.max_episodes")
      ->check(count_in(1));
  app->add_flag("--resume", a->resume, "Continue the run folder's checkpoint exactly");
  app->add_option("--print-every", a->print_every,
                  "Episodes between progress lines when not on a terminal")
      ->check(count_in(1));
  return {app, [a]() { return run_train(*a); }};
}

}  // namespace auvplan::cli
