#pragma once
// Episode metrics as text: JSON for result files and a fixed-width table for the
// terminal. The library never prints; the CLI writes or prints these strings.

#include <string>
#include <utility>
#include <vector>

#include "auvplan/eval/metrics.hpp"

namespace auvplan::eval {

/// Free-form run description written beside the metrics (policy path, scenario,
/// seed, threshold, ...), as (key, value) strings in the order given. Keys must be unique.
using MetricsContext = std::vector<std::pair<std::string, std::string>>;

// JSON conventions for every function below (pretty-printed, 2-space indent,
// keys in declaration order):
//   - Non-finite numbers, which JSON cannot hold, are written as null:
//     min_clearance_m / clearance[i].min_clearance_m null = never within sensing
//     range (+inf); snr_fraction_above and snr_mean_db null = no steps (NaN);
//     final_distance_m null = no target given; any other null = the value was NaN
//     or +-inf (e.g. a non_finite episode); a Summary's mean/std/min/max are null
//     when its count is 0.
//   - snr_settle_step null = the link never settled (the struct's -1).
//   - end is env::to_string(EpisodeEnd), e.g. "reached_target".
//   - A Summary is {"mean", "std", "min", "max", "count"}.

/// One episode: {"end", "success", "collision", "steps", "duration_s", "path_length_m",
/// "energy", "energy_commanded", "final_distance_m", "min_clearance_m",
/// "clearance": [{"name", "min_clearance_m"}, ...], "snr_threshold_db",
/// "snr_fraction_above", "snr_settle_step", "snr_mean_db", "snr_final_db", "episode_return"}.
std::string to_json(const EpisodeMetrics& m);

/// The batch: {"episodes", the five rates, then one Summary per AggregateMetrics
/// field under the field's name}.
std::string to_json(const AggregateMetrics& a);

/// The whole evaluation as one document:
///   {"schema_version": 1, "context": {key: value, ...}, "aggregate": {...},
///    "episodes": [{"index": i, ...to_json(episodes[i])...}, ...]}.
/// Precondition: the keys of `context` are unique.
std::string metrics_json(const std::vector<EpisodeMetrics>& episodes, const AggregateMetrics& agg,
                         const MetricsContext& context = {});

/// A short fixed-width table: a header line, one line per episode for the first
/// `max_rows` (>= 0) episodes, "... N more episodes" when some were left out, then
/// the mean and std of each column over the whole batch and a line of outcome
/// rates. Lines end in '\n'. Non-finite values print as "inf" / "-inf" / "-".
std::string format_table(const std::vector<EpisodeMetrics>& episodes, const AggregateMetrics& agg,
                         int max_rows = 20);

/// The reward terms' per-step magnitudes as a small table: one line per term of (20)
/// with mean, 95th percentile and max of |term| and the share of steps it is not 0,
/// then each term's mean as a fraction of the tracking term's. Lines end in '\n'.
std::string format_reward_magnitudes(const RewardMagnitudes& m);

}  // namespace auvplan::eval
