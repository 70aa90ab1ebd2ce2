#include "auvplan/experiment/schedule.hpp"

#include <filesystem>

#include "auvplan/core/error.hpp"

namespace auvplan::experiment {

std::vector<RunSpec> enumerate_runs(const ExperimentConfig& exp) {
  std::vector<RunSpec> runs;
  for (std::size_t m = 0; m < exp.methods.size(); ++m)
    for (std::size_t s = 0; s < exp.scenarios.size(); ++s)
      for (std::uint64_t seed : exp.seeds) runs.push_back({m, s, seed});
  return runs;
}

std::vector<std::size_t> runs_for_worker(std::size_t run_count, int worker, int workers) {
  AUVPLAN_CHECK(workers >= 1 && worker >= 0 && worker < workers,
                "worker " << worker << " of " << workers << ": expected 0 <= worker < workers");
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(worker); i < run_count;
       i += static_cast<std::size_t>(workers))
    mine.push_back(i);
  return mine;
}

std::string run_dir(const std::string& out_dir, const ExperimentConfig& exp, const RunSpec& run) {
  return (std::filesystem::path(out_dir) / "runs" / exp.methods.at(run.method).name /
          exp.scenarios.at(run.scenario).name / ("seed_" + std::to_string(run.seed)))
      .string();
}

}  // namespace auvplan::experiment
