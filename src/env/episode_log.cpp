#include "auvplan/env/episode_log.hpp"

namespace auvplan::env {

namespace {
std::string name_or_index(const std::string& name, const char* prefix, std::size_t i) {
  return name.empty() ? prefix + std::to_string(i + 1) : name;
}
}  // namespace

EpisodeLog::EpisodeLog(const AuvEnv& env, std::vector<std::string> buoy_names, std::vector<std::string> extra_columns)
    : extra_(extra_columns.size()) {
  auto& h = table_.header;
  h = {"k",     "t",     "x",     "y",     "z",  "psi", "u",  "v",  "w",  "r",  "tau_cmd_u", "tau_cmd_v",
       "tau_cmd_w", "tau_cmd_r", "tau_u", "tau_v", "tau_w", "tau_r", "F1", "F2", "F3", "F4", "F5", "F6",
       "sat1",  "sat2",  "sat3",  "sat4",  "sat5", "sat6", "min_clearance", "collision", "out_of_bounds"};
  const auto& s = env.simulator().scenario();
  buoy_names.resize(s.buoys.size());
  for (std::size_t j = 0; j < s.buoys.size(); ++j) h.push_back("snr_true_" + name_or_index(buoy_names[j], "B", j));
  for (std::size_t j = 0; j < s.buoys.size(); ++j) h.push_back("snr_pred_" + name_or_index(buoy_names[j], "B", j));
  h.push_back("snr_max");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) h.push_back("theta_h_" + name_or_index(s.obstacles[i].name, "O", i));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) h.push_back("theta_v_" + name_or_index(s.obstacles[i].name, "O", i));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    h.push_back("clearance_" + name_or_index(s.obstacles[i].name, "O", i));
  for (const char* c : {"sonar_range", "reward_track", "reward_avoid", "reward_comm", "reward_terminal", "reward", "end"})
    h.emplace_back(c);
  for (auto& c : extra_columns) h.push_back(std::move(c));
}

void EpisodeLog::record(const AuvEnv& env, const std::vector<double>& extra) {
  AUVPLAN_CHECK(extra.size() == extra_, "EpisodeLog::record: " << extra.size() << " extra values, expected " << extra_);
  const Simulator& sim = env.simulator();
  const SimStep& s = sim.last_step();
  const auto& x = sim.state();
  const StepInfo& in = env.info();
  std::vector<double> row;
  row.reserve(table_.header.size());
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
  for (double v : in.snr_true_db) row.push_back(v);
  for (double v : in.snr_pred_db) row.push_back(v);
  row.push_back(in.snr_max_db);
  for (const auto& p : in.parallax) row.push_back(p.theta_h);
  for (const auto& p : in.parallax) row.push_back(p.theta_v);
  for (double c : sim.clearance().clearance) row.push_back(c);
  row.push_back(in.sonar.range);
  row.push_back(in.reward.track);
  row.push_back(in.reward.avoid);
  row.push_back(in.reward.comm);
  row.push_back(in.reward.terminal);
  row.push_back(in.reward.total);
  row.push_back(static_cast<double>(in.end));
  row.insert(row.end(), extra.begin(), extra.end());
  table_.rows.push_back(std::move(row));
}

RolloutResult rollout(AuvEnv& env, std::uint64_t seed, const std::vector<Vec4>& actions,
                      const std::vector<std::string>& buoy_names, bool through_contact) {
  Eigen::VectorXf obs(env.observation_size());
  env.reset(seed, obs);
  EpisodeLog log(env, buoy_names);
  log.record(env);
  RolloutResult r;
  for (const Vec4& tau : actions) {
    const rl::StepOutcome o = env.step_tau(tau, obs);
    ++r.steps;
    log.record(env);
    const EpisodeEnd e = env.info().end;
    const bool contact_end = e == EpisodeEnd::collision || e == EpisodeEnd::out_of_bounds;
    if (e == EpisodeEnd::non_finite || ((o.terminated || o.truncated) && !(through_contact && contact_end))) {
      r.end = e;
      break;
    }
  }
  r.log = std::move(log.table());
  return r;
}

}  // namespace auvplan::env
