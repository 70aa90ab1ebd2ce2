#pragma once
// The CLI's subcommands. Each lives in its own cmd_<name>.cpp, parses its flags
// and calls the library; main.cpp maps exceptions to exit codes.

#include <CLI/CLI.hpp>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace auvplan::cli {

/// Exit codes: 0 success, 1 a run that failed for a reason other than input
/// (e.g. an episode that does not reproduce), 2 bad input (config, scenario,
/// policy file, CLI flags), 130 interrupted.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

/// A count flag's check. CLI11's PositiveNumber would report 0 as "not in range 0.000000 to
/// 1.79769e+308"; this names the real interval (an int's range at most).
inline CLI::Range count_in(int lo, int hi = std::numeric_limits<int>::max()) {
  return CLI::Range(lo, hi);
}

/// Threads per process of `experiment --jobs`: far above any machine it runs on, and small
/// enough that a typo cannot start a million threads.
inline constexpr int kMaxJobs = 1024;

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_simulate(CLI::App& parent);
Command add_check_config(CLI::App& parent);
Command add_snr_map(CLI::App& parent);
Command add_train(CLI::App& parent);
Command add_evaluate(CLI::App& parent);
Command add_replay(CLI::App& parent);
Command add_experiment(CLI::App& parent);
Command add_report(CLI::App& parent);
Command add_docs(CLI::App& parent);
Command add_sensor_sweep(CLI::App& parent);
Command add_render(CLI::App& parent);
Command add_parallax(CLI::App& parent);
Command add_perception_accuracy(CLI::App& parent);

}  // namespace auvplan::cli
