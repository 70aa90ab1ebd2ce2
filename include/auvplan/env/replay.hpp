#pragma once
// Replaying a recorded episode: re-run its commanded wrenches through a fresh
// AuvEnv and compare the new log with the recorded one, cell by cell. The
// environment is deterministic given its seed, so an episode CSV written by
// `simulate` or `evaluate` (with its metadata) must reproduce exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/table.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/episode_log.hpp"

namespace auvplan::env {

/// The replayed episode and how far it is from the recording.
struct ReplayResult {
  Table log;                             // the replayed episode (EpisodeLog columns, no extras)
  EpisodeEnd end = EpisodeEnd::running;  // how the replay ended (running = actions exhausted)
  int steps = 0;                         // actions applied
  double max_deviation = 0.0;     // largest |recorded - replayed| over the compared cells, in the
                                  // column's unit; +inf for a NaN, for inf against a finite value
                                  // and when the row counts differ; inf == inf counts as 0
  std::string worst_column;       // column of max_deviation; "rows" when the row counts differ;
                                  // "" when every cell matches exactly
  int worst_row = -1;             // row of it (for "rows": the first row only one table has);
                                  // -1 when every cell matches exactly
  std::string first_column_over;  // first cell (row-major) whose deviation exceeds the tolerance:
  int first_row_over = -1;        // where the replay starts to diverge; "" and -1 when none
  bool same_end = false;          // the last rows agree on `end` (EpisodeEnd as logged)
  bool reproduces = false;        // same row count, max_deviation <= tolerance and same_end
};

/// Re-runs a recorded episode and compares it with the recording.
///
/// The actions are the commanded wrenches tau_cmd_u..tau_cmd_r of rows 1..n-1 of
/// `recorded` (row k+1 carries the k-th action; row 0 is the start). They are
/// applied with env::rollout(env, seed, actions, buoy_names, through_contact), so
/// `env` must be built as the recording's was (vehicle, scenario, channel, env
/// params including max_steps). Every column of the replayed log is compared with
/// the recorded column of the same name: state x..r, k, t, tau_cmd_*, tau_*, F*,
/// sat*, clearances, snr_*, parallaxes, sonar_range, reward*, end. Extra recorded
/// columns (e.g. a policy's raw outputs) are not env signals and are skipped.
///
/// A prefix of an episode (its first rows) reproduces too: its actions simply run out there.
///
/// Throws ConfigError naming the column when `recorded` lacks a tau_cmd_* column
/// or any column of the replayed log (e.g. a recording of another scenario), when
/// it has no rows, or when `tolerance` is negative or NaN.
ReplayResult replay_episode(AuvEnv& env, const Table& recorded, std::uint64_t seed,
                            const std::vector<std::string>& buoy_names, bool through_contact,
                            double tolerance);

/// The commanded wrenches of rows 1..n-1 of an episode log, in order (n-1 entries).
/// Throws ConfigError naming a missing tau_cmd_* column.
std::vector<Vec4> recorded_actions(const Table& recorded);

/// |a - b| for replay comparisons: 0 when a == b (including inf == inf), +inf
/// when either is NaN, else the absolute difference (+inf for inf vs finite).
double replay_deviation(double a, double b) noexcept;

}  // namespace auvplan::env
