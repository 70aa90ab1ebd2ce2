#pragma once
// What one finished run of an experiment measured, and its result file
// (result.json in the run folder: written last and atomically, so its presence
// marks the run finished).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/eval/metrics.hpp"

namespace auvplan::experiment {

/// Named numbers in a fixed order (CSV columns); NaN = no value.
using NamedValues = std::vector<std::pair<std::string, double>>;

/// The result of one (method, scenario, seed).
struct RunResult {
  std::string method, scenario;
  std::uint64_t seed = 0;
  std::uint64_t config_hash = 0;    // runs::TrainingRun::config_hash of the run's config
  std::string evaluation_key;       // what the evaluation was (episodes, seeds, generalisation)
  std::int64_t train_budget = 0;    // train.max_episodes the run was asked for
  std::int64_t train_episodes = 0;  // episodes it trained
  std::int64_t env_steps = 0;
  std::int64_t updates = 0;
  double train_wall_s = 0.0;   // wall time of training (all resumed parts), s
  NamedValues metrics;         // aggregate_values() of the evaluation
  NamedValues generalisation;  // aggregate_values() on held-out scenarios; empty = none
};

/// The aggregate of an evaluation as named values: success_rate, collision_rate,
/// timeout_rate, out_of_bounds_rate, non_finite_rate, then <summary>_mean and
/// <summary>_std for steps, duration_s, path_length_m, energy, min_clearance_m,
/// final_distance_m, snr_fraction_above, snr_mean_db, episode_return,
/// success_steps, success_path_length_m, success_energy, and min_clearance_m_min.
NamedValues aggregate_values(const eval::AggregateMetrics& agg);

/// Compute time per environment step of training, microseconds (wall / env steps;
/// NaN without steps).
double compute_us_per_step(const RunResult& r) noexcept;

/// The value of a metric key for the summary: a key of `metrics`, "gen_<key>" for
/// `generalisation`, "train_wall_s", "compute_us_per_step", "env_steps"; NaN when absent.
double metric_value(const RunResult& r, const std::string& key);

/// A metric the summary shows: its key (metric_value), column title and unit.
struct MetricInfo {
  std::string key;
  std::string title;
  bool in_table = true;  // a column of summary.md's main table
};

/// The metrics summary.md reports per method (also the keys experiment files may
/// use for `paper` figures and `claims`).
const std::vector<MetricInfo>& summary_metrics();
/// True when `key` names a metric_value (any aggregate value, gen_ ones included).
bool is_metric_key(const std::string& key);

/// result.json text: {"format": "auvplan-experiment-run/1", method, scenario, seed,
/// config_hash (16 hex digits), evaluation_key, train {...}, metrics {...},
/// generalisation {...}}; non-finite numbers are null.
std::string to_json(const RunResult& r);
/// Reads result.json text; throws IoError naming `name` when it is not one.
RunResult parse_run_result(const std::string& json, const std::string& name);
/// Reads a result file; nullopt when it does not exist, IoError when it is damaged.
std::optional<RunResult> read_run_result(const std::string& path);

}  // namespace auvplan::experiment
