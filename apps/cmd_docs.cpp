// auvplan docs: regenerate docs/EXPERIMENTS.md and every committed summary.md from the
// committed results (or, with --check, say which file differs from what they give).

#include <iostream>

#include "auvplan/experiment/results_index.hpp"
#include "auvplan/io/files.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct DocsArgs {
  std::string results = "docs/results", experiments = "configs/experiments";
  std::string out = "docs/EXPERIMENTS.md";
  bool check = false;
};

// A file that cannot be read counts as different: it is not what the results give.
bool same_as_on_disk(const experiment::GeneratedFile& f) {
  try {
    return io::read_file_bytes(f.path) == f.text;
  } catch (const IoError&) {
    return false;
  }
}

int run_docs(const DocsArgs& a) {
  const experiment::ResultsIndex index = experiment::read_results_index(a.experiments, a.results);
  const auto files = experiment::generated_files(index, {}, a.results, a.out);
  std::string stale;
  for (const experiment::GeneratedFile& f : files) {
    if (!a.check) {
      io::write_file_atomic(f.path, f.text);
      std::cout << "docs: wrote " << f.path << '\n';
    } else if (!same_as_on_disk(f)) {
      stale += (stale.empty() ? "" : ", ") + f.path;
    }
  }
  if (!stale.empty()) {
    std::cerr << "auvplan docs: differs from what the committed results give: " << stale
              << "; run `auvplan docs`\n";
    return kExitFailure;
  }
  if (a.check) std::cout << "docs: " << files.size() << " generated files are up to date\n";
  return kExitOk;
}

}  // namespace

Command add_docs(CLI::App& parent) {
  auto* app = parent.add_subcommand(
      "docs",
      "Regenerate docs/EXPERIMENTS.md and each docs/results/<experiment>/summary.md from the "
      "committed results.csv files, README notes and experiment files (run from the checkout)");
  auto a = std::make_shared<DocsArgs>();
  app->add_option("--results", a->results, "Folder of committed results")->capture_default_str();
  app->add_option("--experiments", a->experiments, "Folder of experiment files")
      ->capture_default_str();
  app->add_option("--out", a->out, "The experiments page to write")->capture_default_str();
  app->add_flag("--check", a->check,
                "Write nothing; exit 1 naming each generated file that differs");
  return {app, [a]() { return run_docs(*a); }};
}

}  // namespace auvplan::cli
