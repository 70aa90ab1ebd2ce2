#include "auvplan/rl/pendulum.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/validate.hpp"

namespace auvplan::rl {

namespace {
constexpr const char* kOwner = "pendulum";
constexpr const char* kTag = "AUVPD001";
}  // namespace

Issues validate(const PendulumParams& p) {
  Issues issues;
  IssueSink s(issues, "pendulum");
  s.positive("g", p.g);
  s.positive("m", p.m);
  s.positive("l", p.l);
  s.positive("dt", p.dt);
  s.positive("max_speed", p.max_speed);
  s.positive("max_torque", p.max_torque);
  s.in_range("init_theta", p.init_theta, 0.0, kPi);
  s.non_negative("init_theta_dot", p.init_theta_dot);
  if (p.max_episode_steps < 1)
    s.add("max_episode_steps", "must be >= 1, got " + std::to_string(p.max_episode_steps));
  return issues;
}

double angle_normalize(double x) noexcept {
  // Python's float %: fmod, then shifted into the divisor's sign (CPython float_rem).
  const double two_pi = 2.0 * kPi;
  double r = std::fmod(x + kPi, two_pi);
  if (r != 0.0) {
    if (r < 0.0) r += two_pi;
  } else {
    r = 0.0;
  }
  return r - kPi;
}

Pendulum::Pendulum(const PendulumParams& params) : params_(params) {
  const Issues issues = validate(params);
  if (!issues.empty()) throw ConfigError(format_issues(issues));
}

Eigen::VectorXd Pendulum::action_low() const {
  return Eigen::VectorXd::Constant(1, -params_.max_torque);
}

Eigen::VectorXd Pendulum::action_high() const {
  return Eigen::VectorXd::Constant(1, params_.max_torque);
}

std::vector<std::string> Pendulum::observation_names() const {
  return {"cos_theta", "sin_theta", "theta_dot"};
}

void Pendulum::observe(Eigen::Ref<Eigen::VectorXf> obs) const noexcept {
  obs(0) = static_cast<float>(std::cos(theta_));
  obs(1) = static_cast<float>(std::sin(theta_));
  obs(2) = static_cast<float>(theta_dot_);
}

void Pendulum::reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) {
  AUVPLAN_CHECK(obs.size() == 3, "pendulum: observation size must be 3, got " << obs.size());
  Rng rng(seed);
  theta_ = rng.uniform(-params_.init_theta, params_.init_theta);
  theta_dot_ = rng.uniform(-params_.init_theta_dot, params_.init_theta_dot);
  steps_ = 0;
  started_ = true;
  observe(obs);
}

StepOutcome Pendulum::step(const Eigen::Ref<const Eigen::VectorXf>& action,
                           Eigen::Ref<Eigen::VectorXf> next_obs) noexcept {
  AUVPLAN_CHECK(started_, "pendulum: step() before reset()");
  AUVPLAN_CHECK(action.size() == 1 && next_obs.size() == 3,
                "pendulum: action size must be 1 and observation size 3, got "
                    << action.size() << " and " << next_obs.size());
  const PendulumParams& p = params_;
  StepOutcome outcome;
  // Cost of the state we leave and the clipped torque we apply.
  const double u = std::clamp(static_cast<double>(action(0)), -p.max_torque, p.max_torque);
  const double th = angle_normalize(theta_);
  outcome.reward = -(th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * (u * u));
  // Semi-implicit Euler: velocity first, clipped, then the angle with the new velocity.
  const double accel = 3.0 * p.g / (2.0 * p.l) * std::sin(theta_) + 3.0 / (p.m * p.l * p.l) * u;
  theta_dot_ = std::clamp(theta_dot_ + accel * p.dt, -p.max_speed, p.max_speed);
  theta_ += theta_dot_ * p.dt;
  ++steps_;
  observe(next_obs);
  // std::clamp passes NaN through, so a NaN action shows up here.
  if (!(std::isfinite(theta_) && std::isfinite(theta_dot_) && std::isfinite(outcome.reward))) {
    outcome.non_finite = true;
    outcome.terminated = true;
  }
  outcome.truncated = steps_ >= p.max_episode_steps;
  return outcome;
}

void Pendulum::set_state(double theta, double theta_dot, Eigen::Ref<Eigen::VectorXf> obs) noexcept {
  AUVPLAN_CHECK(obs.size() == 3, "pendulum: observation size must be 3, got " << obs.size());
  theta_ = theta;
  theta_dot_ = theta_dot;
  started_ = true;
  observe(obs);
}

void Pendulum::save_state(ByteWriter& out) const {
  out.tag(kTag);
  out.pod<double>(theta_);
  out.pod<double>(theta_dot_);
  out.pod<std::int32_t>(steps_);
  out.pod<std::uint8_t>(started_ ? 1 : 0);
}

void Pendulum::load_state(ByteReader& in) {
  in.expect_tag(kTag);
  const auto theta = in.pod<double>("theta");
  const auto theta_dot = in.pod<double>("theta_dot");
  const auto steps = in.pod<std::int32_t>("step counter");
  const auto started = in.pod<std::uint8_t>("reset flag");
  if (steps < 0) throw IoError(std::string(kOwner) + ": negative step counter in checkpoint");
  theta_ = theta;
  theta_dot_ = theta_dot;
  steps_ = steps;
  started_ = started != 0;
}

}  // namespace auvplan::rl
