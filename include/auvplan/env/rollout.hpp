#pragma once
// Open-loop rollouts: the vehicle under a given sequence of commanded wrenches,
// logged one row per step (what `auvplan simulate` writes).

#include <string>
#include <vector>

#include "auvplan/core/table.hpp"
#include "auvplan/env/simulator.hpp"

namespace auvplan::env {

/// Why an open-loop rollout stopped.
enum class RolloutEnd { actions_exhausted, collision, out_of_bounds, non_finite };
std::string to_string(RolloutEnd end);

struct RolloutResult {
  Table log;  // columns: see rollout_columns()
  RolloutEnd end = RolloutEnd::actions_exhausted;
  int steps = 0;  // actions applied
};

/// The columns of a rollout log: k, t, x, y, z, psi, u, v, w, r,
/// tau_cmd_{u,v,w,r}, tau_{u,v,w,r} (achieved H F), F1..F6, sat1..sat6 (1 when
/// F_i is on a limit), min_clearance (m, inf when no obstacle is in sensing
/// range), collision, out_of_bounds. Row 0 is the start state with zero
/// actions; row k+1 is the state after the k-th action and carries that action.
std::vector<std::string> rollout_columns();

/// Resets `sim` to its scenario start and applies `actions` in order. Stops
/// early at the first collision, bounds exit or non-finite state unless
/// `stop_on_contact` is false (non-finite always stops).
RolloutResult rollout(Simulator& sim, const std::vector<Vec4>& actions, bool stop_on_contact = true);

}  // namespace auvplan::env
