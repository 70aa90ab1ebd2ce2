#pragma once
// Which runs an experiment has and which worker does each. A run is one
// (method, scenario, seed); its result depends on nothing else, so any split of
// the runs over workers (threads, MPI ranks) gives the same results.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/experiment/experiment_config.hpp"

namespace auvplan::experiment {

/// One run of an experiment, by index into its lists.
struct RunSpec {
  std::size_t method = 0;    // index into ExperimentConfig::methods
  std::size_t scenario = 0;  // index into ExperimentConfig::scenarios
  std::uint64_t seed = 1;    // training seed
};

/// Every run in a fixed order: methods, then scenarios, then seeds (innermost).
std::vector<RunSpec> enumerate_runs(const ExperimentConfig& exp);

/// Indices into a list of `run_count` runs that worker `worker` of `workers` does:
/// i with i % workers == worker, ascending. Precondition: 0 <= worker < workers.
std::vector<std::size_t> runs_for_worker(std::size_t run_count, int worker, int workers);

/// The run's folder: DIR/runs/<method>/<scenario>/seed_<s>.
std::string run_dir(const std::string& out_dir, const ExperimentConfig& exp, const RunSpec& run);

}  // namespace auvplan::experiment
