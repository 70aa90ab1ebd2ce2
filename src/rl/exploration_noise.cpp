#include "auvplan/rl/exploration_noise.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/rl/gaussian_noise.hpp"
#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"

namespace auvplan::rl {

namespace {
constexpr const char* kOwner = "exploration noise";
constexpr const char* kTag = "AUVNZ001";
constexpr const char* kEndTag = "AUVNZEND";
}  // namespace

std::string to_string(NoiseKind kind) {
  switch (kind) {
    case NoiseKind::ornstein_uhlenbeck:
      return "ornstein_uhlenbeck";
    case NoiseKind::gaussian:
      return "gaussian";
  }
  return "?";
}

std::string to_string(NoiseSchedule schedule) {
  switch (schedule) {
    case NoiseSchedule::constant:
      return "constant";
    case NoiseSchedule::exponential:
      return "exponential";
    case NoiseSchedule::linear:
      return "linear";
  }
  return "?";
}

bool parse_noise_kind(const std::string& text, NoiseKind& out) {
  for (NoiseKind k : {NoiseKind::ornstein_uhlenbeck, NoiseKind::gaussian})
    if (text == to_string(k)) return out = k, true;
  return false;
}

bool parse_noise_schedule(const std::string& text, NoiseSchedule& out) {
  for (NoiseSchedule s :
       {NoiseSchedule::constant, NoiseSchedule::exponential, NoiseSchedule::linear})
    if (text == to_string(s)) return out = s, true;
  return false;
}

Issues validate(const NoiseParams& p, const std::string& prefix) {
  Issues issues;
  IssueSink s(issues, prefix);
  s.positive("theta", p.theta);
  s.non_negative("sigma", p.sigma);
  s.finite("mu", p.mu);
  s.positive("dt", p.dt);
  // Beyond theta dt = 1 the recursion overshoots mu every step (a < 0), and
  // beyond 2 it diverges.
  if (std::isfinite(p.theta) && std::isfinite(p.dt) && p.theta > 0 && p.dt > 0 &&
      p.theta * p.dt > 1.0)
    s.add("dt", "theta * dt must be <= 1 for a mean-reverting discrete process, got " +
                    IssueSink::num(p.theta * p.dt) + " (theta " + IssueSink::num(p.theta) + ")");
  s.non_negative("sigma_min", p.sigma_min);
  if (std::isfinite(p.sigma_min) && std::isfinite(p.sigma) && p.sigma_min > p.sigma)
    s.add("sigma_min",
          "must be <= sigma (" + IssueSink::num(p.sigma) + "), got " + IssueSink::num(p.sigma_min));
  if (!(std::isfinite(p.decay) && p.decay > 0 && p.decay <= 1))
    s.add("decay", "must be in (0, 1], got " + IssueSink::num(p.decay));
  if (p.decay_episodes < 1)
    s.add("decay_episodes", "must be >= 1, got " + std::to_string(p.decay_episodes));
  return issues;
}

double scheduled_sigma(const NoiseParams& p, std::int64_t episode) noexcept {
  const auto k = static_cast<double>(std::max<std::int64_t>(episode, 0));
  switch (p.schedule) {
    case NoiseSchedule::constant:
      return p.sigma;
    case NoiseSchedule::exponential:
      return std::max(p.sigma_min, p.sigma * std::pow(p.decay, k));
    case NoiseSchedule::linear: {
      const double frac = std::min(k, static_cast<double>(p.decay_episodes)) / p.decay_episodes;
      return p.sigma - (p.sigma - p.sigma_min) * frac;
    }
  }
  return p.sigma;
}

ExplorationNoise::ExplorationNoise(const NoiseParams& params, const Eigen::VectorXd& scale,
                                   std::uint64_t seed)
    : params_(params), scale_(scale), rng_(seed) {
  Issues issues = validate(params);
  IssueSink s(issues, "noise");
  if (scale.size() < 1) s.add("scale", "must have >= 1 entries (one per action dimension), got 0");
  for (Eigen::Index i = 0; i < scale.size(); ++i)
    s.positive("scale[" + std::to_string(i) + "]", scale(i));
  if (!issues.empty()) throw ConfigError(format_issues(issues));
  sigma_ = scheduled_sigma(params_, 0);
}

void ExplorationNoise::reset(std::int64_t episode) noexcept {
  episode_ = episode;
  sigma_ = scheduled_sigma(params_, episode);
  restart();
}

void ExplorationNoise::save(ByteWriter& out) const {
  // Tag, identity, schedule position, process state, then the random stream.
  out.tag(kTag);
  out.pod<std::int32_t>(static_cast<std::int32_t>(kind()));
  out.pod<std::int64_t>(scale_.size());
  out.pod<std::int64_t>(episode_);
  out.pod<double>(sigma_);
  out.pod<std::int64_t>(x_.size());
  out.values(x_);
  out.rng(rng_);
  out.tag(kEndTag);
}

void ExplorationNoise::load(ByteReader& in) {
  in.expect_tag(kTag);
  const auto kind_code = in.pod<std::int32_t>("kind");
  const auto dim = in.pod<std::int64_t>("size");
  if (kind_code != static_cast<std::int32_t>(kind()) || dim != scale_.size())
    throw IoError(std::string(kOwner) + ": checkpoint holds kind code " +
                  std::to_string(kind_code) + " with " + std::to_string(dim) +
                  " dimensions; this noise is " + to_string(kind()) + " with " +
                  std::to_string(scale_.size()) + "; build the noise from the checkpoint's config");
  const auto episode = in.pod<std::int64_t>("episode");
  const auto sigma = in.pod<double>("sigma");
  const auto state_size = in.pod<std::int64_t>("state size");
  if (state_size != x_.size())
    throw IoError(std::string(kOwner) + ": checkpoint process state has " +
                  std::to_string(state_size) + " entries, expected " + std::to_string(x_.size()));
  // Read into scratch so that a truncated stream leaves this noise unchanged.
  Eigen::VectorXd x_new(x_.size());
  in.values(x_new, "process state");
  const Rng::Snapshot snap = in.rng("random stream");
  in.expect_tag(kEndTag);
  episode_ = episode;
  sigma_ = sigma;
  x_ = x_new;
  rng_.restore(snap);
}

std::unique_ptr<ExplorationNoise> make_exploration_noise(const NoiseParams& params,
                                                         const Eigen::VectorXd& scale,
                                                         std::uint64_t seed) {
  switch (params.kind) {
    case NoiseKind::ornstein_uhlenbeck:
      return std::make_unique<OrnsteinUhlenbeckNoise>(params, scale, seed);
    case NoiseKind::gaussian:
      return std::make_unique<GaussianNoise>(params, scale, seed);
  }
  throw ConfigError("noise.kind: unknown noise kind");
}

}  // namespace auvplan::rl
