#pragma once
// One row per step of an AuvEnv episode, with every signal: what `simulate`
// and `evaluate` write and what `replay` reads back.

#include <string>
#include <vector>

#include "auvplan/core/table.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/episode_schema.hpp"

namespace auvplan::env {

/// Builds the episode table of an AuvEnv. Columns (declared in episode_schema.hpp), in order:
///   k, t, x, y, z, psi, u, v, w, r,
///   tau_cmd_{u,v,w,r} (commanded), tau_{u,v,w,r} (achieved H F), F1..F6, sat1..sat6,
///   min_clearance (m, inf when nothing is in sensing range), collision, out_of_bounds,
///   snr_true_<buoy> and snr_pred_<buoy> per buoy (dB), snr_max (predicted, dB),
///   theta_h_<obstacle>, theta_v_<obstacle> (rad), clearance_<obstacle> (m, inf when out of range),
///   sonar_range (m), reward_track, reward_avoid, reward_comm, reward_terminal, reward,
///   end (EpisodeEnd as an integer: 0 running, 1 reached_target, 2 collision,
///   3 out_of_bounds, 4 step_limit, 5 non_finite),
/// then any extra columns the caller names (e.g. the policy's raw outputs).
/// Row 0 is the state after reset with zero actions; row k+1 is the state after the
/// k-th action and carries that action. Names come from the scenario (B1, C3, ...)
/// or are numbered when empty.
class EpisodeLog {
 public:
  EpisodeLog(const AuvEnv& env, std::vector<std::string> buoy_names,
             std::vector<std::string> extra_columns = {});

  /// Appends the env's current step; `extra` must match the extra columns.
  void record(const AuvEnv& env, const std::vector<double>& extra = {});
  const Table& table() const noexcept { return table_; }
  Table& table() noexcept { return table_; }

 private:
  Table table_;
  EpisodeColumns columns_;  // of table_.header
  std::size_t extra_ = 0;
};

/// Why an open-loop rollout stopped: the episode end, or the actions ran out.
struct RolloutResult {
  Table log;
  EpisodeEnd end = EpisodeEnd::running;  // running = actions exhausted first
  int steps = 0;                         // actions applied
};

/// Resets `env` with `seed`, applies `actions` (commanded tau) in order and logs
/// every step. Stops at the episode's end (target, collision, bounds, step limit,
/// non-finite) unless `through_contact`, which ignores collision and bounds
/// (but the step limit still applies; non-finite always stops).
RolloutResult rollout(AuvEnv& env, std::uint64_t seed, const std::vector<Vec4>& actions,
                      const std::vector<std::string>& buoy_names, bool through_contact = false);

}  // namespace auvplan::env
