#include "auvplan/reward/reward.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::reward {

std::string to_string(TrackingMode m) { return m == TrackingMode::state ? "state" : "position"; }

std::string to_string(AvoidanceMode m) {
  switch (m) {
    case AvoidanceMode::parallax_hv:
      return "parallax_hv";
    case AvoidanceMode::parallax_h:
      return "parallax_h";
    case AvoidanceMode::sonar:
      return "sonar";
    case AvoidanceMode::off:
      return "off";
  }
  return "?";
}

std::string to_string(CommMode m) {
  switch (m) {
    case CommMode::predictor:
      return "predictor";
    case CommMode::disk:
      return "disk";
    case CommMode::off:
      return "off";
  }
  return "?";
}

std::string to_string(AngleUnit u) { return u == AngleUnit::degrees ? "degrees" : "radians"; }

std::string to_string(SnrReference r) {
  return r == SnrReference::threshold ? "threshold" : "absolute";
}

bool parse_snr_reference(const std::string& s, SnrReference& out) {
  for (SnrReference r : {SnrReference::absolute, SnrReference::threshold})
    if (s == to_string(r)) return out = r, true;
  return false;
}

bool parse_angle_unit(const std::string& s, AngleUnit& out) {
  for (AngleUnit u : {AngleUnit::radians, AngleUnit::degrees})
    if (s == to_string(u)) return out = u, true;
  return false;
}

bool parse_tracking_mode(const std::string& s, TrackingMode& out) {
  if (s == "state")
    out = TrackingMode::state;
  else if (s == "position")
    out = TrackingMode::position;
  else
    return false;
  return true;
}

bool parse_avoidance_mode(const std::string& s, AvoidanceMode& out) {
  for (AvoidanceMode m : {AvoidanceMode::parallax_hv, AvoidanceMode::parallax_h,
                          AvoidanceMode::sonar, AvoidanceMode::off})
    if (s == to_string(m)) return out = m, true;
  return false;
}

bool parse_comm_mode(const std::string& s, CommMode& out) {
  for (CommMode m : {CommMode::predictor, CommMode::disk, CommMode::off})
    if (s == to_string(m)) return out = m, true;
  return false;
}

Issues validate(const RewardParams& p) {
  Issues issues;
  IssueSink s(issues, "reward");
  s.non_negative("k1", p.k1);
  s.non_negative("k2", p.k2);
  s.non_negative("k3", p.k3);
  s.in_range("snr_threshold_db", p.snr_threshold_db, -100.0, 200.0);
  s.positive("disk_range", p.disk_range);
  s.positive("sonar_scale", p.sonar_scale);
  s.non_negative("collision_penalty", p.collision_penalty);
  s.non_negative("bounds_penalty", p.bounds_penalty);
  s.non_negative("goal_bonus", p.goal_bonus);
  return issues;
}

double tracking_term(const RewardParams& p, const Vec8& e) noexcept {
  return p.tracking == TrackingMode::state ? -e.norm() : -e.head<3>().norm();
}

namespace {

double avoidance_radians(const RewardParams& p, const RewardInputs& in) noexcept {
  switch (p.avoidance) {
    case AvoidanceMode::parallax_hv:
      return -(in.parallax_h_sum + in.parallax_v_sum);
    case AvoidanceMode::parallax_h:
      return -in.parallax_h_sum;
    case AvoidanceMode::sonar:
      // A range of 0 means contact; cap it so the term stays finite.
      return std::isfinite(in.sonar_range) ? -p.sonar_scale / std::max(in.sonar_range, 1e-3) : 0.0;
    case AvoidanceMode::off:
      return 0.0;
  }
  return 0.0;
}

}  // namespace

double avoidance_term(const RewardParams& p, const RewardInputs& in) noexcept {
  constexpr double kDegreesPerRadian = 57.295779513082320876798;
  const double r = avoidance_radians(p, in);
  return p.angle_unit == AngleUnit::degrees ? r * kDegreesPerRadian : r;
}

double comm_term(const RewardParams& p, const RewardInputs& in) noexcept {
  const double reference_db = p.snr_reference == SnrReference::threshold ? p.snr_threshold_db : 0.0;
  switch (p.comm) {
    case CommMode::predictor:
      // Eq. (19): 0 when connected, else -1 / (SNR_max against the reference, as a linear
      // power ratio).
      return in.snr_max_db >= p.snr_threshold_db
                 ? 0.0
                 : -std::pow(10.0, (reference_db - in.snr_max_db) / 10.0);
    case CommMode::disk:
      // Disconnected pays what the SNR term pays just below the threshold.
      return in.nearest_buoy_distance <= p.disk_range
                 ? 0.0
                 : -std::pow(10.0, (reference_db - p.snr_threshold_db) / 10.0);
    case CommMode::off:
      return 0.0;
  }
  return 0.0;
}

double terminal_term(const RewardParams& p, const RewardInputs& in) noexcept {
  double r = 0.0;
  if (in.collided) r -= p.collision_penalty;
  if (in.left_bounds) r -= p.bounds_penalty;
  if (in.reached_target) r += p.goal_bonus;
  return r;
}

RewardBreakdown compute_reward(const RewardParams& p, const RewardInputs& in) noexcept {
  RewardBreakdown b;
  b.track = p.k1 * tracking_term(p, in.state_error);
  b.avoid = p.k2 * avoidance_term(p, in);
  b.comm = p.k3 * comm_term(p, in);
  b.terminal = terminal_term(p, in);
  b.total = b.track + b.avoid + b.comm + b.terminal;
  return b;
}

}  // namespace auvplan::reward
