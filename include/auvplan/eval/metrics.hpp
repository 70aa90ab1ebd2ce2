#pragma once
// Episode metrics for `auvplan evaluate`: what one logged episode achieved
// (outcome, path, energy, clearance, link quality, return) and their summary
// over a batch of episodes.

#include <optional>
#include <string>
#include <vector>

#include "auvplan/core/table.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/env/auv_env.hpp"

namespace auvplan::eval {

/// The closest an episode came to one obstacle.
struct ObstacleClearance {
  std::string name;      // the suffix of its clearance_<name> column
  double min_clearance;  // m, +inf when the obstacle was never within sensing range
};

/// What one episode achieved. "Step rows" are rows 1..n of the episode table
/// (n = steps); row 0 is the state after reset and carries no action, so it
/// counts only where the state itself matters (path start, clearances).
struct EpisodeMetrics {
  // ---- outcome ----
  env::EpisodeEnd end = env::EpisodeEnd::running;  // `end` of the last row
  bool success = false;                            // end == reached_target
  // An obstacle was touched at any row (collision column != 0) or end == collision;
  // true also when a through-contact episode went on afterwards.
  bool collision = false;
  int steps = 0;            // actions applied: rows - 1, >= 0
  double duration_s = 0.0;  // t of the last row - t of row 0

  // ---- path and effort ----
  double path_length_m = 0.0;  // sum over rows of |p_{i+1} - p_i|, p = (x, y, z), world frame
  // E_total: sum over step rows of tau_u^2 + tau_v^2 + tau_w^2 + tau_r^2 of the achieved
  // wrench (tau_* columns), in N^2 (N^2 m^2 for the yaw term).
  double energy = 0.0;
  double energy_commanded = 0.0;  // the same over the commanded wrench (tau_cmd_* columns)
  double final_distance_m = 0.0;  // m, |p_last - target|; NaN when no target was given

  // ---- safety ----
  double min_clearance_m = 0.0;  // min over all rows of min_clearance; +inf: never in range
  std::vector<ObstacleClearance> clearance;  // one per clearance_<name> column, column order

  // ---- communication (snr_max, dB) ----
  double snr_threshold_db = 0.0;    // the threshold used below
  double snr_fraction_above = 0.0;  // share of step rows >= threshold, [0, 1]; NaN if no steps
  // Smallest `k` (the column's value at a step row) from which every later step row is
  // >= threshold; -1 when the last row is below or there are no steps.
  int snr_settle_step = -1;
  double snr_mean_db = 0.0;   // mean over the step rows; NaN when there are no steps
  double snr_final_db = 0.0;  // at the last row (row 0 when there are no steps)

  // ---- learning signal ----
  double episode_return = 0.0;  // undiscounted sum of `reward` over the step rows
};

/// Computes the metrics of one episode from its table as written by
/// env::EpisodeLog (see episode_log.hpp for the columns; extra columns are
/// ignored). Reads k, t, x, y, z, tau_{u,v,w,r}, tau_cmd_{u,v,w,r},
/// min_clearance, collision, snr_max, reward, end and every clearance_<name>.
/// snr_max >= snr_threshold_db counts as "above"; a NaN entry counts as below.
/// Non-finite positions, wrenches or rewards (a non_finite episode) propagate
/// into path_length_m, energy and episode_return; NaN clearances are skipped.
/// `target` (world frame, m) sets final_distance_m.
/// Throws ConfigError when a column is missing ("episode table: no column
/// 'snr_max'"), the table has no rows, a row's length differs from the header,
/// the last `end` is not an EpisodeEnd code 0..5, or snr_threshold_db is not finite.
EpisodeMetrics compute_metrics(const Table& log, double snr_threshold_db,
                               const std::optional<Vec3>& target = std::nullopt);

/// Statistics of one quantity over a batch, taken over its finite values only.
struct Summary {
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (divides by count)
  double min = 0.0;
  double max = 0.0;
  int count = 0;  // finite values used; 0 makes mean, std, min and max NaN
};

/// Summarises the finite entries of `values` (NaN and +-inf are left out).
Summary summarize(const std::vector<double>& values);

/// What a batch of episodes achieved. Rates are fractions of `episodes` in
/// [0, 1] (NaN when episodes == 0); summaries skip non-finite values, so
/// min_clearance_m counts only episodes that ever sensed an obstacle and
/// final_distance_m only episodes evaluated with a target.
struct AggregateMetrics {
  int episodes = 0;
  double success_rate = 0.0;        // end == reached_target
  double collision_rate = 0.0;      // EpisodeMetrics::collision (any contact)
  double timeout_rate = 0.0;        // end == step_limit
  double out_of_bounds_rate = 0.0;  // end == out_of_bounds
  double non_finite_rate = 0.0;     // end == non_finite

  Summary steps;
  Summary duration_s;
  Summary path_length_m;
  Summary energy;
  Summary min_clearance_m;
  Summary final_distance_m;
  Summary snr_fraction_above;
  Summary snr_mean_db;
  Summary episode_return;
  // Over the episodes whose SNR ends above the threshold (snr_settle_step >= 0): the step
  // from which it stays there; `count` of them is how many settle.
  Summary snr_settle_step;

  // Over successful episodes only: the cost of getting there. success_min_clearance_m.min is
  // the closest pass of Fig. 14(d).
  Summary success_steps;
  Summary success_path_length_m;
  Summary success_energy;
  Summary success_min_clearance_m;
  // Over the episodes without a contact: a collided episode's clearance is 0 or below, which
  // would count a crash as a close pass.
  Summary clean_min_clearance_m;
};

/// Aggregates per-episode metrics (any order; an empty batch gives NaN rates
/// and empty summaries).
AggregateMetrics aggregate(const std::vector<EpisodeMetrics>& episodes);

/// How large one term of the reward (20) is per step, as it enters the reward (weighted:
/// reward_track is K1 times (7), reward_avoid K2 times (18), reward_comm K3 times (19)).
struct TermMagnitude {
  double mean_abs = 0.0;          // mean of |term| over the step rows
  double p95_abs = 0.0;           // 95th percentile of |term| (nearest rank: the ceil(0.95 n)-th)
  double max_abs = 0.0;           // largest |term|
  double nonzero_fraction = 0.0;  // share of step rows where the term is not 0
};

/// The four terms of (20) over the step rows of a batch of episode logs; a term that
/// cannot matter shows here as orders of magnitude below the others (docs/MODEL.md).
struct RewardMagnitudes {
  int steps = 0;  // step rows counted (rows 1..n of each log; row 0 has no reward)
  TermMagnitude track, avoid, comm, terminal;
};

/// Reads reward_track, reward_avoid, reward_comm and reward_terminal of every step row of
/// `logs` (env::EpisodeLog tables). Non-finite entries are left out. Throws ConfigError
/// when a log lacks one of those columns or `logs` holds no step row.
RewardMagnitudes reward_magnitudes(const std::vector<const Table*>& logs);

}  // namespace auvplan::eval
