#include "auvplan/experiment/runner.hpp"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "auvplan/io/files.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/evaluation_files.hpp"
#include "auvplan/runs/training_run.hpp"

namespace auvplan::experiment {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kWallColumn = 19;  // wall_s of runs::train_log_header()

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Everything one run needs, built from the experiment.
struct RunSetup {
  io::RunConfig config;
  std::optional<io::ScenarioFile> scenario;
  std::string dir;
};

RunSetup setup(const ExperimentConfig& exp, const RunSpec& run, const std::string& out_dir) {
  const ScenarioSpec& s = exp.scenarios.at(run.scenario);
  RunSetup r{run_config(exp, exp.methods.at(run.method), s, run.seed), std::nullopt,
             run_dir(out_dir, exp, run)};
  if (!s.file.empty()) r.scenario = io::load_scenario(s.file);
  if (exp.evaluation.which == runs::PolicyChoice::best && r.config.train.eval_every_episodes <= 0)
    throw ConfigError(exp.path + ": evaluation.which: best needs validation, but method '" +
                      exp.methods.at(run.method).name +
                      "' trains with train.eval_every_episodes: 0; set it or use which: final");
  return r;
}

RunState state_of(const ExperimentConfig& exp, std::uint64_t hash, std::int64_t budget,
                  const std::string& dir) {
  const std::optional<RunResult> done = read_run_result(result_path(dir));
  // A result from an earlier version of the library records the hash of its config as
  // that version wrote it; the run folder's config, read by this version, decides.
  if (done && done->config_hash != hash && runs::folder_config_hash(dir) != hash)
    throw ConfigError(
        dir +
        ": holds a run of another config (the experiment file changed); delete the folder or "
        "choose another --out");
  if (done && done->train_budget == budget && done->evaluation_key == evaluation_key(exp))
    return RunState::finished;
  if (done || fs::exists(runs::train_paths(dir).checkpoint)) return RunState::partial;
  return RunState::fresh;
}

/// The policy on held-out generated scenarios.
NamedValues generalise(const ExperimentConfig& exp, runs::LoadedPolicy& policy) {
  io::RunConfig gen = io::load_config(exp.generalisation.generator);
  gen.generator->params.hull = policy.config.vehicle.hull;
  const runs::Evaluation ev =
      runs::evaluate_policy(policy, runs::generated_source(*gen.generator),
                            exp.generalisation.episodes, exp.generalisation.seed, 0);
  return aggregate_values(ev.aggregate);
}

RunResult evaluate_run(const ExperimentConfig& exp, const RunSpec& run, const RunSetup& s,
                       const runs::TrainingRun& training, const runs::TrainOutcome& trained) {
  runs::LoadedPolicy policy = runs::load_policy(runs::run_policy_path(s.dir, exp.evaluation.which));
  const env::ScenarioSource source = runs::scenario_source(s.config, s.scenario);
  const runs::Evaluation ev = runs::evaluate_policy(
      policy, source, exp.evaluation.episodes, exp.evaluation.seed, exp.evaluation.keep_episodes);
  runs::write_evaluation_episodes((fs::path(s.dir) / "eval").string(), ev, policy, source);
  RunResult r;
  r.method = exp.methods[run.method].name;
  r.scenario = exp.scenarios[run.scenario].name;
  r.seed = run.seed;
  r.config_hash = training.config_hash();
  r.evaluation_key = evaluation_key(exp);
  r.train_budget = s.config.train.max_episodes;
  r.train_episodes = trained.result.episodes;
  r.env_steps = trained.result.env_steps;
  r.updates = trained.result.updates;
  const Table& log = training.log();
  r.train_wall_s = log.rows.empty() ? 0.0 : log.rows.back()[kWallColumn];
  r.metrics = aggregate_values(ev.aggregate);
  if (exp.has_generalisation) r.generalisation = generalise(exp, policy);
  return r;
}

/// The finished result in the run folder `dir`, named by its slot `run`: state_of checks that
/// the folder holds the slot's config, so a run copied in from another experiment, where its
/// method had another name, is this method's run.
std::optional<RunResult> read_slot_result(const ExperimentConfig& exp, const RunSpec& run,
                                          const std::string& dir) {
  std::optional<RunResult> r = read_run_result(result_path(dir));
  if (r) {
    r->method = exp.methods[run.method].name;
    r->scenario = exp.scenarios[run.scenario].name;
    r->seed = run.seed;
  }
  return r;
}

}  // namespace

std::string evaluation_key(const ExperimentConfig& exp) {
  std::string key = "episodes=" + std::to_string(exp.evaluation.episodes) +
                    " seed=" + std::to_string(exp.evaluation.seed) +
                    " keep=" + std::to_string(exp.evaluation.keep_episodes);
  // Keys of runs evaluated before `which` existed stay as they were.
  if (exp.evaluation.which != runs::PolicyChoice::final)
    key += " which=" + runs::to_string(exp.evaluation.which);
  if (exp.has_generalisation)
    key += " generalisation=" + fs::path(exp.generalisation.generator).filename().string() + ":" +
           std::to_string(exp.generalisation.episodes) + ":" +
           std::to_string(exp.generalisation.seed);
  return key;
}

std::string result_path(const std::string& run_folder) {
  return (fs::path(run_folder) / "result.json").string();
}

RunState run_state(const ExperimentConfig& exp, const RunSpec& run, const std::string& out_dir) {
  const RunSetup s = setup(exp, run, out_dir);
  const runs::TrainingRun training(s.config, s.scenario, s.dir);
  return state_of(exp, training.config_hash(), s.config.train.max_episodes, s.dir);
}

RunOutcome execute_run(const ExperimentConfig& exp, const RunSpec& run, const std::string& out_dir,
                       const std::atomic<bool>* stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunSetup s = setup(exp, run, out_dir);
  RunOutcome out;
  out.spec = run;
  out.dir = s.dir;
  runs::TrainingRun training(s.config, s.scenario, s.dir);
  out.state_before = state_of(exp, training.config_hash(), s.config.train.max_episodes, s.dir);
  // A finished run is only read back.
  if (out.state_before == RunState::finished) {
    out.result = *read_slot_result(exp, run, s.dir);
    out.wall_s = seconds_since(t0);
    return out;
  }
  // Train (or continue the checkpoint), then evaluate; result.json goes last.
  const runs::TrainOutcome trained =
      training.run(fs::exists(runs::train_paths(s.dir).checkpoint), stop);
  if (trained.result.status == rl::TrainStatus::stopped) {
    out.stopped = true;
    out.wall_s = seconds_since(t0);
    return out;
  }
  if (trained.result.status == rl::TrainStatus::non_finite)
    throw Error(s.dir + ": training stopped on a non-finite step: " + trained.result.message);
  out.result = evaluate_run(exp, run, s, training, trained);
  io::write_file_atomic(result_path(s.dir), to_json(out.result));
  out.wall_s = seconds_since(t0);
  return out;
}

ShareSummary run_share(const ExperimentConfig& exp, const std::string& out_dir, int worker,
                       int workers, int threads, const std::atomic<bool>* stop,
                       const RunCallback& on_run) {
  const std::vector<RunSpec> all = enumerate_runs(exp);
  const std::vector<std::size_t> mine = runs_for_worker(all.size(), worker, workers);
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  ShareSummary sum;
  // Each thread takes the next run of the share until none is left or a stop.
  auto work = [&]() {
    for (;;) {
      if (stop && stop->load()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size()) return;
      const RunSpec& run = all[mine[k]];
      try {
        const RunOutcome o = execute_run(exp, run, out_dir, stop);
        const std::lock_guard<std::mutex> lock(mu);
        if (o.stopped)
          ++sum.stopped;
        else
          ++sum.finished;
        if (o.state_before == RunState::finished) ++sum.skipped;
        if (on_run) on_run(o);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mu);
        sum.failures.push_back(e.what());
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(mine.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return sum;
}

std::vector<RunResult> collect_results(const ExperimentConfig& exp, const std::string& out_dir) {
  std::vector<RunResult> results;
  for (const RunSpec& run : enumerate_runs(exp)) {
    const std::string dir = run_dir(out_dir, exp, run);
    std::optional<RunResult> r = read_slot_result(exp, run, dir);
    if (!r)
      throw IoError(result_path(dir) +
                    ": missing; the run has not finished (run the experiment again to finish it)");
    results.push_back(std::move(*r));
  }
  return results;
}

}  // namespace auvplan::experiment
