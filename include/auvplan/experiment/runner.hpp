#pragma once
// Running an experiment's runs: train (or resume, or skip when finished), then
// evaluate, each run in its own folder under DIR/runs (schedule.hpp). A worker
// does its share of the runs (runs_for_worker) on a few threads; separate
// TrainingRun objects share no mutable state, so threads need no locks beyond
// the progress callback, which is called under one.
//
// Run folder: a runs::TrainingRun folder plus
//   eval/episode_NNN.csv (+ .meta.yaml)  the first evaluation.keep_episodes step logs
//   result.json                          written last: the run is finished

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "auvplan/experiment/experiment_config.hpp"
#include "auvplan/experiment/run_result.hpp"
#include "auvplan/experiment/schedule.hpp"

namespace auvplan::experiment {

/// What a run folder holds, compared with what the experiment asks for.
enum class RunState {
  fresh,     // nothing yet: train from the start
  partial,   // a checkpoint (or an out-of-date result): resume training, then evaluate
  finished,  // result.json with this config hash, budget and evaluation: skip
};

/// The evaluation settings as one string (stored in result.json; a change re-evaluates).
std::string evaluation_key(const ExperimentConfig& exp);

/// Where result.json of a run folder is.
std::string result_path(const std::string& run_folder);

/// The state of the run's folder. Throws ConfigError when it holds a run of
/// another config (another hash): remove it or use another output folder.
RunState run_state(const ExperimentConfig& exp, const RunSpec& run, const std::string& out_dir);

/// What happened to one run.
struct RunOutcome {
  RunSpec spec;
  std::string dir;
  RunState state_before = RunState::fresh;
  bool stopped = false;  // the stop flag ended training; a checkpoint was written
  RunResult result;      // valid unless stopped
  double wall_s = 0.0;   // this call's wall time, s
};

/// Does one run: skips it when finished, else trains (resuming a checkpoint) and
/// evaluates, writing result.json last. Throws Error subclasses for bad input or
/// a run that could not train (a non-finite step).
RunOutcome execute_run(const ExperimentConfig& exp, const RunSpec& run, const std::string& out_dir,
                       const std::atomic<bool>* stop = nullptr);

/// The tally of a worker's share.
struct ShareSummary {
  int finished = 0;  // result.json present at the end (skipped ones included)
  int skipped = 0;   // were finished already
  int stopped = 0;
  std::vector<std::string> failures;  // "run folder: message", one per failed run
};

using RunCallback = std::function<void(const RunOutcome&)>;

/// Runs worker `worker` of `workers`'s share of enumerate_runs(exp) on `threads`
/// (>= 1) threads. A failed run is recorded and the others go on; the stop flag
/// ends the share after the runs in progress stop. `on_run` gets every outcome.
ShareSummary run_share(const ExperimentConfig& exp, const std::string& out_dir, int worker,
                       int workers, int threads, const std::atomic<bool>* stop,
                       const RunCallback& on_run);

/// Every run's result from its result.json, in enumerate_runs order. Throws IoError
/// naming the first run without a result.
std::vector<RunResult> collect_results(const ExperimentConfig& exp, const std::string& out_dir);

}  // namespace auvplan::experiment
