// auvplan experiment: methods x scenarios x seeds of a paper comparison, trained,
// evaluated and reported; spread over threads, or over MPI ranks under mpirun.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "auvplan/experiment/report.hpp"
#include "auvplan/experiment/runner.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/policy_choice.hpp"
#include "command.hpp"
#include "mpi_session.hpp"
#include "progress.hpp"
#include "stop_signals.hpp"

namespace auvplan::cli {

namespace {

struct ExperimentArgs {
  std::string config, out;
  std::optional<int> jobs, seeds;
  std::optional<std::int64_t> episodes;
  std::optional<std::string> which;
};

std::string outcome_line(const experiment::ExperimentConfig& exp, const experiment::RunOutcome& o) {
  const std::string name = exp.methods[o.spec.method].name + " / " +
                           exp.scenarios[o.spec.scenario].name + " / seed " +
                           std::to_string(o.spec.seed);
  if (o.stopped) return "run " + name + ": interrupted, checkpoint written";
  const experiment::RunResult& r = o.result;
  char buf[256];
  std::snprintf(
      buf, sizeof buf, ": success %3.0f%%  steps %6.1f  train %s%s",
      100.0 * experiment::metric_value(r, "success_rate"),
      experiment::metric_value(r, "steps_mean"), format_duration(r.train_wall_s).c_str(),
      o.state_before == experiment::RunState::finished ? "  (finished before; skipped)" : "");
  return "run " + name + buf;
}

int run_experiment(const ExperimentArgs& a) {
  experiment::ExperimentConfig exp = experiment::load_experiment(a.config);
  if (a.seeds) {
    exp.seeds.clear();
    for (int s = 1; s <= *a.seeds; ++s) exp.seeds.push_back(static_cast<std::uint64_t>(s));
  }
  if (a.episodes) exp.train_episodes = *a.episodes;
  if (a.which) runs::parse_policy_choice(*a.which, exp.evaluation.which);
  const std::string out = a.out.empty() ? "experiments/" + exp.name : a.out;

  MpiSession mpi;
  const StopSignals signals;  // from here on a signal ends in a clean stop
  const int jobs = a.jobs.value_or(
      mpi.active() ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const std::size_t total = experiment::enumerate_runs(exp).size();
  if (mpi.rank() == 0)
    std::cout << "experiment " << exp.name << ": " << total << " runs into " << out << " on "
              << mpi.size() << " process(es) x " << jobs << " thread(s)\n"
              << std::flush;

  // One experiment per folder (under mpirun rank 0 holds it for the job); each run's
  // folder is locked again by its training.
  std::optional<io::FolderLock> lock;
  if (mpi.rank() == 0) {
    lock.emplace(out);
    io::remove_stale_temporaries((std::filesystem::path(out) / "report").string());
  }
  const experiment::ShareSummary share = experiment::run_share(
      exp, out, mpi.rank(), mpi.size(), jobs, &StopSignals::requested(),
      [&](const experiment::RunOutcome& o) {
        std::cout << mpi.prefix() << outcome_line(exp, o) << '\n' << std::flush;
      });
  for (const std::string& f : share.failures)
    std::cerr << "auvplan experiment: " << mpi.prefix() << f << '\n';

  // Every rank learns the totals; rank 0 writes the report once all runs are in.
  const long long failed = mpi.sum(static_cast<long long>(share.failures.size()));
  const long long stopped = mpi.sum(share.stopped + (StopSignals::requested().load() ? 1 : 0));
  const long long skipped = mpi.sum(share.skipped);
  if (stopped > 0) {
    if (mpi.rank() == 0)
      std::cout
          << "experiment: interrupted; run the same command again to resume where it stopped\n";
    return kExitInterrupted;
  }
  if (failed > 0) {
    if (mpi.rank() == 0)
      std::cerr << "auvplan experiment: " << failed << " of " << total
                << " runs failed; no report written\n";
    return kExitFailure;
  }
  if (mpi.rank() != 0) return kExitOk;
  const std::string report = (std::filesystem::path(out) / "report").string();
  const std::vector<std::string> files =
      experiment::write_report(exp, experiment::collect_results(exp, out), out, report);
  std::cout << "experiment: " << total << " runs (" << skipped << " finished before); wrote "
            << files.size() << " report files in " << report << '\n';
  return kExitOk;
}

}  // namespace

Command add_experiment(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "experiment",
      "Train and evaluate methods x scenarios x seeds of an experiment file and write its report "
      "(under mpirun the runs are spread over the ranks)");
  auto a = std::make_shared<ExperimentArgs>();
  app->add_option("config", a->config, "Experiment YAML (configs/experiments/*.yaml)")->required();
  app->add_option(
      "--out", a->out,
      "Experiment folder (default experiments/<name>); finished runs in it are skipped");
  app->add_option("--jobs", a->jobs,
                  "Worker threads per process, 1 to 1024 (default: the core count, 1 under "
                  "mpirun)")
      ->check(count_in(1, kMaxJobs));
  app->add_option("--seeds", a->seeds, "Use seeds 1..N instead of the file's (quick runs)")
      ->check(CLI::Range(1, experiment::kMaxSeeds));
  app->add_option("--episodes", a->episodes,
                  "Training episodes per run instead of the file's (quick runs)")
      ->check(count_in(1));
  app->add_option("--which", a->which,
                  "Evaluate each run's final policy or its best on validation instead of the "
                  "file's evaluation.which (best needs train.eval_every_episodes > 0)")
      ->check(CLI::IsMember({"best", "final"}));
  return {app, [a]() { return run_experiment(*a); }};
}

}  // namespace auvplan::cli
