#include "auvplan/env/rollout.hpp"

namespace auvplan::env {

std::string to_string(RolloutEnd end) {
  switch (end) {
    case RolloutEnd::actions_exhausted: return "actions_exhausted";
    case RolloutEnd::collision: return "collision";
    case RolloutEnd::out_of_bounds: return "out_of_bounds";
    case RolloutEnd::non_finite: return "non_finite";
  }
  return "?";
}

std::vector<std::string> rollout_columns() {
  return {"k",        "t",        "x",        "y",        "z",        "psi",   "u",     "v",     "w",
          "r",        "tau_cmd_u", "tau_cmd_v", "tau_cmd_w", "tau_cmd_r", "tau_u", "tau_v", "tau_w", "tau_r",
          "F1",       "F2",       "F3",       "F4",       "F5",       "F6",    "sat1",  "sat2",  "sat3",
          "sat4",     "sat5",     "sat6",     "min_clearance", "collision", "out_of_bounds"};
}

namespace {
std::vector<double> row_of(const Simulator& sim, const SimStep& s) {
  const auto& x = sim.state();
  std::vector<double> row;
  row.reserve(33);
  row.push_back(sim.steps());
  row.push_back(sim.steps() * sim.dt());
  for (int i = 0; i < 4; ++i) row.push_back(x.eta(i));
  for (int i = 0; i < 4; ++i) row.push_back(x.nu(i));
  for (int i = 0; i < 4; ++i) row.push_back(s.tau_cmd(i));
  for (int i = 0; i < 4; ++i) row.push_back(s.tau(i));
  for (int i = 0; i < 6; ++i) row.push_back(s.thrust(i));
  for (int i = 0; i < 6; ++i) row.push_back(s.saturated[static_cast<std::size_t>(i)] ? 1.0 : 0.0);
  row.push_back(sim.clearance().min_clearance);
  row.push_back(s.collision ? 1.0 : 0.0);
  row.push_back(s.out_of_bounds ? 1.0 : 0.0);
  return row;
}
}  // namespace

RolloutResult rollout(Simulator& sim, const std::vector<Vec4>& actions, bool stop_on_contact) {
  RolloutResult result;
  result.log.header = rollout_columns();
  sim.reset();
  result.log.rows.push_back(row_of(sim, sim.last_step()));
  for (const Vec4& tau : actions) {
    const SimStep& s = sim.step(tau);
    ++result.steps;
    result.log.rows.push_back(row_of(sim, s));
    if (s.non_finite) {
      result.end = RolloutEnd::non_finite;
      break;
    }
    if (stop_on_contact && s.collision) {
      result.end = RolloutEnd::collision;
      break;
    }
    if (stop_on_contact && s.out_of_bounds) {
      result.end = RolloutEnd::out_of_bounds;
      break;
    }
  }
  return result;
}

}  // namespace auvplan::env
