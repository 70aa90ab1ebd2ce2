#pragma once
// docs/EXPERIMENTS.md and the committed results behind it. Each experiment whose results
// are committed has a folder RESULTS/<name>/ (name = the experiment file's `name`):
//   results.csv   every run and metric, as `experiment` wrote it (the only numbers)
//   README.md     hand-written: the command, the wall time, what the verdicts support
//   summary.md    generated from results.csv and the experiment file (rebuild_summary)
// EXPERIMENTS.md is RESULTS/README.md (the introduction), then one section per experiment
// file with committed results (README.md, then the summary's tables and verdicts), then the
// experiment files without results. Nothing in it is typed in twice, so a test can
// regenerate it and fail on any difference.

#include <string>
#include <vector>

#include "auvplan/experiment/experiment_config.hpp"
#include "auvplan/experiment/run_result.hpp"

namespace auvplan::experiment {

/// One experiment's committed results, read back.
struct CommittedResults {
  ExperimentConfig exp;
  std::string notes_md;  // its README.md
  std::vector<RunResult> results;
};

/// Everything EXPERIMENTS.md is made of.
struct ResultsIndex {
  std::string intro_md;                    // RESULTS/README.md
  std::vector<CommittedResults> sections;  // in experiment-name order
  std::vector<ExperimentConfig> not_run;   // experiment files without a results folder
};

/// Reads every *.yaml of `experiments_dir` (load_experiment) and, where
/// `results_root`/<name>/results.csv exists, its README.md (required) and results.
/// Throws ConfigError / IoError naming the file.
ResultsIndex read_results_index(const std::string& experiments_dir,
                                const std::string& results_root);

/// How the generated text names the two folders (as a reader of the repository sees
/// them, not where this process found them), e.g. "docs/results", "configs/experiments".
struct IndexNames {
  std::string results = "docs/results";
  std::string experiments = "configs/experiments";
};

/// EXPERIMENTS.md text.
std::string experiments_markdown(const ResultsIndex& index, const IndexNames& names);

/// A file the index generates, with its text.
struct GeneratedFile {
  std::string path;
  std::string text;
};

/// Every generated file: each `results_root`/<name>/summary.md, then `experiments_md_path`.
std::vector<GeneratedFile> generated_files(const ResultsIndex& index, const IndexNames& names,
                                           const std::string& results_root,
                                           const std::string& experiments_md_path);

}  // namespace auvplan::experiment
