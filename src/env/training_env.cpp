#include "auvplan/env/training_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::env {

namespace {
constexpr std::uint64_t kScenarioStream = 0x5CE9A210;
}

std::uint64_t scenario_seed(std::uint64_t reset_seed) noexcept {
  return Rng::derived(reset_seed, kScenarioStream).next_u64();
}

double EpisodeSummary::snr_mean_db() const noexcept {
  return steps > 0 ? snr_sum_db / steps : std::numeric_limits<double>::quiet_NaN();
}

TrainingEnv::TrainingEnv(const VehicleConfig& vehicle, const EnvParams& params,
                         ScenarioSource source)
    : vehicle_(vehicle), params_(params), source_(std::move(source)) {
  if (source_.fixed.has_value() == source_.generator.has_value())
    throw ConfigError("training environment: give either a scenario or a generator, not " +
                      std::string(source_.fixed ? "both" : "neither"));
  if (source_.generator) {
    const Issues issues = world::validate(*source_.generator);
    if (!issues.empty()) throw ConfigError("generator: " + format_issues(issues));
    build(world::generate_scenario(*source_.generator, scenario_seed(0)));
  } else {
    build(*source_.fixed);
  }
}

void TrainingEnv::build(const world::ScenarioParams& scenario) {
  env_ = std::make_unique<AuvEnv>(vehicle_, scenario, source_.channel, params_, source_.water);
}

std::vector<std::string> TrainingEnv::buoy_names() const {
  if (!generated() && !source_.buoy_names.empty()) return source_.buoy_names;
  return std::vector<std::string>(scenario().buoys.size());
}

void TrainingEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) {
  reset_seed_ = seed;
  if (generated()) build(world::generate_scenario(*source_.generator, scenario_seed(seed)));
  env_->reset(seed, obs);
  summary_ = EpisodeSummary{};
  summary_.min_clearance = env_->simulator().clearance().min_clearance;
  summary_.final_distance = env_->info().distance_to_target;
  summary_.snr_final_db = env_->info().snr_max_db;
}

rl::StepOutcome TrainingEnv::step(const Eigen::Ref<const Eigen::VectorXf>& action,
                                  Eigen::Ref<Eigen::VectorXf> next_obs) noexcept {
  const rl::StepOutcome out = env_->step(action, next_obs);
  const StepInfo& info = env_->info();
  EpisodeSummary& s = summary_;
  ++s.steps;
  s.episode_return += out.reward;
  s.end = info.end;
  if (!out.non_finite) {
    s.reward_sum.track += info.reward.track;
    s.reward_sum.avoid += info.reward.avoid;
    s.reward_sum.comm += info.reward.comm;
    s.reward_sum.terminal += info.reward.terminal;
    s.reward_sum.total += info.reward.total;
    s.min_clearance = std::min(s.min_clearance, env_->simulator().clearance().min_clearance);
    s.snr_sum_db += info.snr_max_db;
    s.snr_final_db = info.snr_max_db;
    s.final_distance = info.distance_to_target;
  }
  return out;
}

namespace {

// The record keeps the layout of EpisodeSummary as a struct: the 4 padding bytes after
// each int are written as zeros and skipped on reading.
void write_padding(ByteWriter& out) { out.pod<std::int32_t>(0); }

void write_summary(ByteWriter& out, const EpisodeSummary& s) {
  out.pod<std::int32_t>(s.steps);
  write_padding(out);
  out.pod<double>(s.episode_return);
  for (double term : {s.reward_sum.track, s.reward_sum.avoid, s.reward_sum.comm,
                      s.reward_sum.terminal, s.reward_sum.total})
    out.pod<double>(term);
  out.pod<std::int32_t>(static_cast<std::int32_t>(s.end));
  write_padding(out);
  for (double v : {s.min_clearance, s.snr_sum_db, s.snr_final_db, s.final_distance})
    out.pod<double>(v);
}

EpisodeSummary read_summary(ByteReader& in) {
  auto skip_padding = [&] { in.pod<std::int32_t>("episode summary"); };
  EpisodeSummary s;
  s.steps = in.pod<std::int32_t>("episode summary");
  skip_padding();
  s.episode_return = in.pod<double>("episode summary");
  for (double* term : {&s.reward_sum.track, &s.reward_sum.avoid, &s.reward_sum.comm,
                       &s.reward_sum.terminal, &s.reward_sum.total})
    *term = in.pod<double>("episode summary");
  const auto end = in.pod<std::int32_t>("episode summary");
  if (end < 0 || end > static_cast<std::int32_t>(EpisodeEnd::non_finite))
    in.fail("episode end code " + std::to_string(end) + " is unknown; corrupt data");
  s.end = static_cast<EpisodeEnd>(end);
  skip_padding();
  for (double* v : {&s.min_clearance, &s.snr_sum_db, &s.snr_final_db, &s.final_distance})
    *v = in.pod<double>("episode summary");
  return s;
}

}  // namespace

void TrainingEnv::save_state(ByteWriter& out) const {
  out.tag("TRAINENV");
  out.pod<std::uint64_t>(reset_seed_);
  write_summary(out, summary_);
  env_->save_state(out);
}

void TrainingEnv::load_state(ByteReader& in) {
  in.expect_tag("TRAINENV");
  const auto seed = in.pod<std::uint64_t>("reset seed");
  const EpisodeSummary summary = read_summary(in);
  // A generated episode's water is a function of its reset seed: draw it again.
  if (generated()) build(world::generate_scenario(*source_.generator, scenario_seed(seed)));
  env_->load_state(in);
  reset_seed_ = seed;
  summary_ = summary;
}

}  // namespace auvplan::env
