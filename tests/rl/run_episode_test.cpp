#include "auvplan/rl/run_episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "support/byte_stream.hpp"

namespace auvplan::rl {
namespace {

// A counter that terminates (true terminal state) after `length` steps and
// pays the step number, so a return is a closed-form sum.
class CountdownEnv final : public Env {
 public:
  explicit CountdownEnv(int length) : length_(length) {}
  int observation_size() const noexcept override { return 1; }
  int action_size() const noexcept override { return 1; }
  Eigen::VectorXd action_low() const override { return Eigen::VectorXd::Constant(1, -1); }
  Eigen::VectorXd action_high() const override { return Eigen::VectorXd::Constant(1, 1); }
  std::vector<std::string> observation_names() const override { return {"step"}; }
  void reset(std::uint64_t, Eigen::Ref<Eigen::VectorXf> obs) override {
    k_ = 0;
    obs(0) = 0;
  }
  StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>&,
                   Eigen::Ref<Eigen::VectorXf> next_obs) noexcept override {
    ++k_;
    next_obs(0) = static_cast<float>(k_);
    return {static_cast<double>(k_), k_ >= length_, false, false};
  }

 private:
  int length_;
  int k_ = 0;
};

// Energy shaping far from the top (Astrom & Furuta 2000), a PD law near it.
// With I = m l^2 / 3 the energy relative to upright at rest is
//   E = I theta_dot^2 / 2 + m g (l / 2) (cos theta - 1) = theta_dot^2 / 6 + 5 (cos theta - 1),
// and the dynamics give dE/dt = theta_dot u, so u = -k E theta_dot pumps energy in
// while E < 0. Near the top the linearisation theta'' = 15 theta + 3 u is
// stabilised by u = -(10 theta + 2 theta_dot): theta'' = -15 theta - 6 theta_dot.
void swing_up(const Eigen::Ref<const Eigen::VectorXf>& obs, Eigen::Ref<Eigen::VectorXf> action) {
  const double c = obs(0), s = obs(1), w = obs(2);
  const double theta = std::atan2(s, c);
  double u;
  if (c > 0.9) {
    u = -(10.0 * theta + 2.0 * w);
  } else {
    const double energy = w * w / 6.0 + 5.0 * (c - 1.0);
    // At rest at the bottom theta_dot = 0 gives no pump: kick it.
    u = -100.0 * energy * (w != 0.0 ? w : 1.0);
  }
  action(0) = static_cast<float>(std::clamp(u, -2.0, 2.0));
}

TEST(RunEpisode, ReturnIsTheSumOfRewardsAndTruncationIsReported) {
  Pendulum env;
  const PolicyFn policy = [](const Eigen::Ref<const Eigen::VectorXf>& obs,
                             Eigen::Ref<Eigen::VectorXf> a) { a(0) = -obs(2); };
  const EpisodeResult r = run_episode(env, policy, 21);
  // Replay by hand: same seed, same policy.
  Pendulum ref;
  Eigen::VectorXf obs(3), a(1);
  ref.reset(21, obs);
  double ret = 0;
  for (int k = 0; k < 200; ++k) {
    a(0) = -obs(2);
    ret += ref.step(a, obs).reward;
  }
  EXPECT_EQ(r.episode_return, ret);
  EXPECT_EQ(r.length, 200);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.non_finite);

  const EpisodeResult cut = run_episode(env, policy, 21, 50);
  EXPECT_EQ(cut.length, 50);
  EXPECT_TRUE(cut.truncated);
}

TEST(RunEpisode, StopsAtATerminalState) {
  CountdownEnv env(7);
  const EpisodeResult r = run_episode(
      env,
      [](const Eigen::Ref<const Eigen::VectorXf>&, Eigen::Ref<Eigen::VectorXf> a) { a(0) = 0; }, 0);
  EXPECT_EQ(r.length, 7);
  EXPECT_EQ(r.episode_return, 28.0);  // 1 + 2 + ... + 7
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  // The interface's defaults: no state snapshots.
  EXPECT_FALSE(env.supports_state_io());
  ::auvplan::test::ByteStream ss;
  EXPECT_THROW(env.save_state(ss), IoError);
  EXPECT_THROW(env.load_state(ss), IoError);
}

TEST(RunEpisode, ScriptedSwingUpSolvesPendulum) {
  // Gym's Pendulum-v1 is considered solved around -200 per episode; a random
  // policy scores about -1200. The brief's bar is a mean better than -400.
  Pendulum env;
  double sum = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const EpisodeResult r = run_episode(env, swing_up, seed);
    EXPECT_EQ(r.length, 200);
    sum += r.episode_return;
    // Every episode ends balanced at the top.
    // What "balanced at the top" means here: within 0.01 rad and 0.01 rad/s.
    constexpr double kBalanced = 0.01;
    EXPECT_LT(std::abs(angle_normalize(env.theta())), kBalanced) << "seed " << seed;
    EXPECT_LT(std::abs(env.theta_dot()), kBalanced) << "seed " << seed;
  }
  const double mean = sum / 10;
  EXPECT_GT(mean, -400.0);
  RecordProperty("mean_return", std::to_string(mean));
  // Starting at rest straight down is the hardest case: the kick must start the pump.
  Eigen::VectorXf obs(3);
  env.reset(0, obs);
  env.set_state(kPi, 0.0, obs);
  Eigen::VectorXf a(1);
  double ret = 0;
  for (int k = 0; k < 200; ++k) {
    swing_up(obs, a);
    ret += env.step(a, obs).reward;
  }
  constexpr double kBalanced = 0.01;  // what "balanced at the top" means here: within 0.01 rad
  EXPECT_LT(std::abs(angle_normalize(env.theta())), kBalanced);
  EXPECT_GT(ret, -600.0);
}

}  // namespace
}  // namespace auvplan::rl
