// auvplan report: rebuild an experiment's summary.md from its results.csv alone.

#include <iostream>

#include "auvplan/experiment/report.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct ReportArgs {
  std::string experiment, dir;
};

int run_report(const ReportArgs& a) {
  const experiment::ExperimentConfig exp = experiment::load_experiment(a.experiment);
  std::cout << "report: wrote " << experiment::rebuild_summary(exp, a.dir) << '\n';
  return kExitOk;
}

}  // namespace

Command add_report(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "report",
      "Rebuild DIR/summary.md from DIR/results.csv (e.g. docs/results/<experiment>) and the "
      "experiment file's methods, labels and claims");
  auto a = std::make_shared<ReportArgs>();
  app->add_option("dir", a->dir, "Folder holding results.csv")->required();
  app->add_option("--experiment", a->experiment, "The experiment file the results come from")
      ->required();
  return {app, [a]() { return run_report(*a); }};
}

}  // namespace auvplan::cli
