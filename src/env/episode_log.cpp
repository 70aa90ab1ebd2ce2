#include "auvplan/env/episode_log.hpp"

#include <algorithm>

namespace auvplan::env {

EpisodeLog::EpisodeLog(const AuvEnv& env, std::vector<std::string> buoy_names,
                       std::vector<std::string> extra_columns)
    : columns_({}), extra_(extra_columns.size()) {
  const auto& s = env.simulator().scenario();
  buoy_names.resize(s.buoys.size());
  std::vector<std::string> obstacle_names;
  for (const auto& o : s.obstacles) obstacle_names.push_back(o.name);
  auto& h = table_.header;
  h = episode_header(buoy_names, obstacle_names);
  for (auto& c : extra_columns) h.push_back(std::move(c));
  columns_ = EpisodeColumns(h);
}

void EpisodeLog::record(const AuvEnv& env, const std::vector<double>& extra) {
  AUVPLAN_CHECK(extra.size() == extra_,
                "EpisodeLog::record: " << extra.size() << " extra values, expected " << extra_);
  const Simulator& sim = env.simulator();
  const SimStep& s = sim.last_step();
  const auto& x = sim.state();
  const StepInfo& in = env.info();
  AUVPLAN_CHECK(in.snr_true_db.size() == columns_.family(EpisodeFamily::snr_true).size() &&
                    in.parallax.size() == columns_.family(EpisodeFamily::theta_h).size(),
                "EpisodeLog::record: the env's buoys or obstacles differ from the log's columns");
  std::vector<double> row(table_.header.size());
  const auto set = [&](EpisodeColumn c, double v) { row[columns_.index(c)] = v; };
  const auto set_from = [&](EpisodeColumn first, int i, double v) {
    set(static_cast<EpisodeColumn>(static_cast<int>(first) + i), v);
  };
  const auto set_family = [&](EpisodeFamily f, std::size_t j, double v) {
    row[columns_.family(f)[j]] = v;
  };

  // State, wrenches and thrusters.
  set(EpisodeColumn::k, sim.steps());
  set(EpisodeColumn::t, sim.steps() * sim.dt());
  for (int i = 0; i < 4; ++i) set_from(EpisodeColumn::x, i, x.eta(i));
  for (int i = 0; i < 4; ++i) set_from(EpisodeColumn::u, i, x.nu(i));
  for (int i = 0; i < 4; ++i) set_from(EpisodeColumn::tau_cmd_u, i, s.tau_cmd(i));
  for (int i = 0; i < 4; ++i) set_from(EpisodeColumn::tau_u, i, s.tau(i));
  for (int i = 0; i < 6; ++i) set_from(EpisodeColumn::thrust_1, i, s.thrust(i));
  for (int i = 0; i < 6; ++i)
    set_from(EpisodeColumn::sat_1, i, s.saturated[static_cast<std::size_t>(i)] ? 1.0 : 0.0);

  // Contact, channel and perception.
  set(EpisodeColumn::min_clearance, sim.clearance().min_clearance);
  set(EpisodeColumn::collision, s.collision ? 1.0 : 0.0);
  set(EpisodeColumn::out_of_bounds, s.out_of_bounds ? 1.0 : 0.0);
  for (std::size_t j = 0; j < in.snr_true_db.size(); ++j)
    set_family(EpisodeFamily::snr_true, j, in.snr_true_db[j]);
  for (std::size_t j = 0; j < in.snr_pred_db.size(); ++j)
    set_family(EpisodeFamily::snr_pred, j, in.snr_pred_db[j]);
  set(EpisodeColumn::snr_max, in.snr_max_db);
  for (std::size_t i = 0; i < in.parallax.size(); ++i) {
    set_family(EpisodeFamily::theta_h, i, in.parallax[i].theta_h);
    set_family(EpisodeFamily::theta_v, i, in.parallax[i].theta_v);
  }
  const auto& clearance = sim.clearance().clearance;
  for (std::size_t i = 0; i < clearance.size(); ++i)
    set_family(EpisodeFamily::clearance, i, clearance[i]);
  set(EpisodeColumn::sonar_range, in.sonar.range);

  // Reward terms and the outcome.
  set(EpisodeColumn::reward_track, in.reward.track);
  set(EpisodeColumn::reward_avoid, in.reward.avoid);
  set(EpisodeColumn::reward_comm, in.reward.comm);
  set(EpisodeColumn::reward_terminal, in.reward.terminal);
  set(EpisodeColumn::reward, in.reward.total);
  set(EpisodeColumn::end, end_code(in.end));
  std::copy(extra.begin(), extra.end(), row.end() - static_cast<std::ptrdiff_t>(extra_));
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
    if (e == EpisodeEnd::non_finite ||
        ((o.terminated || o.truncated) && !(through_contact && contact_end))) {
      r.end = e;
      break;
    }
  }
  r.log = std::move(log.table());
  return r;
}

}  // namespace auvplan::env
