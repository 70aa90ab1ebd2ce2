#pragma once
// The report of an experiment, from its run results and run folders:
//   results.csv                      one row per run (results_csv)
//   summary.md                       mean +- std over seeds per method, the paper's figures,
//                                    and a sentence per comparison (summary_markdown)
//   trajectories_<scenario>.png      each method's first evaluation episode per seed over
//                                    the scenario's top view
//   bars.png                         path length, steps, energy and compute time per step
//   learning_curves_<scenario>.png   smoothed episode return, mean over seeds, min-max band
// Each figure is written as PNG and, beside it with the same name, as SVG (vector shapes,
// for papers). Files are written only into the folder the caller names, atomically.

#include <array>
#include <string>
#include <vector>

#include "auvplan/eval/statistics.hpp"
#include "auvplan/experiment/experiment_config.hpp"
#include "auvplan/experiment/run_result.hpp"

namespace auvplan::experiment {

/// Mean and spread over seeds of one metric (finite values only).
struct SeedStats {
  double mean = 0.0;  // NaN when n == 0
  double std = 0.0;   // sample standard deviation (divides by n - 1); 0 when n == 1, NaN when 0
  int n = 0;          // finite values used
};
SeedStats seed_stats(const std::vector<double>& values);

/// The value of `key` for each seed's run of (method, scenario), in result order.
std::vector<double> seed_values(const std::vector<RunResult>& results, const std::string& method,
                                const std::string& scenario, const std::string& key);

/// Column names of results.csv: method, scenario, seed, every aggregate_values name,
/// gen_<name> for each when any run has generalisation values, train_episodes,
/// env_steps, updates, train_wall_s, compute_us_per_step.
std::vector<std::string> results_header(const std::vector<RunResult>& results);
/// results.csv text: the header, then one row per result; numbers in shortest
/// round-trip form, non-finite ones as "nan" / "inf".
std::string results_csv(const std::vector<RunResult>& results);

/// Reads results.csv text (results_csv's layout; `name` for errors) back into run results:
/// method, scenario, seed, the metric columns (gen_ ones into generalisation), budget,
/// episodes, steps, updates and wall time; compute_us_per_step is derived again. Throws
/// IoError naming the file and line of anything else. At most 100,000 rows.
std::vector<RunResult> parse_results_csv(const std::string& text, const std::string& name);

/// The verdict on a claim from the per-seed values of its two methods (`a` is
/// claim.method's, `b` claim.than's), by Welch's two-sided t-test: "we agree" or "we
/// disagree" (with t, df and p) only at p < 0.05, else "not significant (...)", and
/// "undecided" when a side has fewer than 2 finite values.
std::string claim_verdict(const ClaimSpec& claim, const std::vector<double>& a,
                          const std::vector<double>& b);

/// The four outcomes of a claim, as claim_verdict words them.
enum class Verdict { agree, disagree, not_significant, undecided };
std::string to_string(Verdict v);
/// The verdict of `claim` from Welch's test of its two methods' per-seed values.
Verdict decide_claim(const ClaimSpec& claim, const eval::WelchTest& test);
/// How many claims got each verdict, indexed by Verdict.
struct VerdictCounts {
  std::array<int, 4> of{};
};
/// One markdown table row per claim and scenario of `exp`: experiment, scenario, source,
/// "metric lower|higher: `method` (preset) mean against `than` (preset) mean", verdict and p,
/// decided as in summary_markdown; each verdict is tallied into `counts`.
std::string claim_rows_markdown(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                                VerdictCounts& counts);

/// summary.md text.
std::string summary_markdown(const ExperimentConfig& exp, const std::vector<RunResult>& results);

/// Checks that results read from `source` (a results.csv) belong to `exp` before a summary is
/// built from them: every row's method and scenario are the experiment file's, every metric
/// a claim or a paper figure names is a column, and each method a claim compares has at
/// least 2 seeds (a test needs them). Throws IoError naming the file and the first problem.
void check_results_fit(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                       const std::string& source);

/// Rebuilds `results_dir`/summary.md from `results_dir`/results.csv alone (no run folders):
/// the numbers, intervals and verdicts of write_report's summary for `exp`. Returns the
/// path written. Throws IoError for a missing or damaged results.csv, or one that does not
/// fit `exp` (check_results_fit).
std::string rebuild_summary(const ExperimentConfig& exp, const std::string& results_dir);

/// Writes results.csv, summary.md and the figures into `report_dir` (created);
/// `out_dir` is the experiment folder whose runs/ hold the logs. Returns the files written.
std::vector<std::string> write_report(const ExperimentConfig& exp,
                                      const std::vector<RunResult>& results,
                                      const std::string& out_dir, const std::string& report_dir);

}  // namespace auvplan::experiment
