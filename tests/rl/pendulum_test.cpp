#include "auvplan/rl/pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "support/byte_stream.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

Eigen::VectorXf act(float u) { return Eigen::VectorXf::Constant(1, u); }

TEST(PendulumParams, DefaultsAreGymsAndBadFieldsAreNamed) {
  const PendulumParams d;
  EXPECT_TRUE(validate(d).empty());
  EXPECT_EQ(d.g, 10.0);
  EXPECT_EQ(d.max_speed, 8.0);
  EXPECT_EQ(d.max_torque, 2.0);
  EXPECT_EQ(d.dt, 0.05);
  EXPECT_EQ(d.max_episode_steps, 200);
  PendulumParams p;
  p.g = -1;
  p.max_episode_steps = 0;
  p.init_theta = 4;
  const Issues issues = validate(p);
  ASSERT_EQ(issues.size(), 3u) << format_issues(issues);
  EXPECT_EQ(issues[0].path + ": " + issues[0].message, "pendulum.g: must be > 0, got -1");
  EXPECT_THROW(Pendulum{p}, ConfigError);
}

TEST(Pendulum, AngleNormalizeIsGymsFloorModulo) {
  EXPECT_EQ(angle_normalize(0.0), 0.0);
  EXPECT_NEAR(angle_normalize(kPi / 2), kPi / 2, test::tol::kRoundoff);
  EXPECT_NEAR(angle_normalize(-kPi / 2), -kPi / 2, test::tol::kRoundoff);
  EXPECT_NEAR(angle_normalize(3 * kPi / 2), -kPi / 2, test::tol::kRoundoff);
  // Half-open at the top of the range: pi maps to -pi (numpy gives the same).
  EXPECT_EQ(angle_normalize(kPi), -kPi);
  EXPECT_EQ(angle_normalize(-kPi), -kPi);
  EXPECT_NEAR(angle_normalize(5.0), 5.0 - 2 * kPi, test::tol::kRoundoff);
  Rng rng(6);
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.uniform(-60, 60);
    const double r = angle_normalize(x);
    ASSERT_GE(r, -kPi);
    ASSERT_LT(r, kPi);
    const double turns = (x - r) / (2 * kPi);
    ASSERT_NEAR(turns, std::round(turns), test::tol::kDouble);
    // The reward only uses r^2, where Gym's convention and wrap_angle's agree.
    ASSERT_NEAR(r * r, wrap_angle(x) * wrap_angle(x), test::tol::kDouble);
  }
}

TEST(Pendulum, InterfaceShapesAndNames) {
  Pendulum env;
  EXPECT_EQ(env.observation_size(), 3);
  EXPECT_EQ(env.action_size(), 1);
  EXPECT_EQ(env.action_low(), Eigen::VectorXd::Constant(1, -2.0));
  EXPECT_EQ(env.action_high(), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(env.observation_names(),
            (std::vector<std::string>{"cos_theta", "sin_theta", "theta_dot"}));
  EXPECT_TRUE(env.supports_state_io());
}

TEST(Pendulum, GoldenStepsDerivedByHand) {
  Pendulum env;
  Eigen::VectorXf obs(3);
  // Step 1 from theta = pi/2 (horizontal), theta_dot = 0, u = 1:
  //   reward  = -((pi/2)^2 + 0.1 * 0 + 0.001 * 1) = -(2.4674011002723395 + 0.001)
  //           = -2.4684011002723394
  //   accel   = 3 * 10 / 2 * sin(pi/2) + 3 / 1 * 1 = 15 + 3 = 18
  //   thdot'  = 0 + 18 * 0.05 = 0.9
  //   theta'  = pi/2 + 0.9 * 0.05 = 1.6157963267948965
  //   obs     = [cos theta', sin theta', 0.9] = [-sin 0.045, cos 0.045, 0.9]
  //           = [-0.044984814, 0.998987671, 0.9]
  env.set_state(kPi / 2, 0.0, obs);
  StepOutcome o = env.step(act(1.0f), obs);
  EXPECT_NEAR(o.reward, -2.4684011002723394, test::tol::kShortChain);
  EXPECT_NEAR(env.theta_dot(), 0.9, test::tol::kRoundoff);
  EXPECT_NEAR(env.theta(), 1.6157963267948965, test::tol::kRoundoff);
  EXPECT_EQ(obs(0), static_cast<float>(-0.0449848140376601));
  EXPECT_EQ(obs(1), static_cast<float>(0.9989876708478425));
  EXPECT_EQ(obs(2), 0.9f);
  EXPECT_FALSE(o.terminated);
  EXPECT_FALSE(o.truncated);

  // Step 2, u = -5 clipped to -2:
  //   reward  = -(1.6157963267948965^2 + 0.1 * 0.9^2 + 0.001 * 4)
  //           = -(2.61079776968388 + 0.081 + 0.004)
  //           = -2.69579776968388
  //   accel   = 15 sin(pi/2 + 0.045) - 6 = 15 cos 0.045 - 6
  //   thdot'  = 0.9 + 0.05 (15 cos 0.045 - 6) = 0.6 + 0.75 cos 0.045 = 1.3492407531358817
  //   theta'  = 1.6157963267948965 + 0.05 * 1.3492407531358817 = 1.6832583644516905
  o = env.step(act(-5.0f), obs);
  EXPECT_NEAR(o.reward, -2.69579776968388, test::tol::kShortChain);
  EXPECT_NEAR(env.theta_dot(), 1.3492407531358817, test::tol::kShortChain);
  EXPECT_NEAR(env.theta(), 1.6832583644516905, test::tol::kShortChain);

  // Speed clip: theta = pi/2, theta_dot = 7.9, u = 2:
  //   reward  = -(2.4674011002723395 + 0.1 * 62.41 + 0.004) = -8.71240110027234
  //   thdot'  = 7.9 + (15 + 6) * 0.05 = 8.95 -> clipped to 8; theta' = pi/2 + 8 * 0.05 = pi/2 + 0.4
  env.set_state(kPi / 2, 7.9, obs);
  o = env.step(act(2.0f), obs);
  EXPECT_NEAR(o.reward, -8.71240110027234, test::tol::kShortChain);
  EXPECT_EQ(env.theta_dot(), 8.0);
  EXPECT_NEAR(env.theta(), kPi / 2 + 0.4, test::tol::kRoundoff);

  // Unwrapped angle: theta = 5 (normalised 5 - 2 pi = -1.2831853071795862),
  // theta_dot = -3, u = 0.5:
  //   reward  = -(1.2831853071795862^2 + 0.1 * 9 + 0.001 * 0.25) = -2.546814532561569
  //   thdot'  = -3 + (15 sin 5 + 1.5) * 0.05 = -3 + (-14.383864119947077 + 1.5) * 0.05
  //           = -3.644193205997354
  //   theta'  = 5 + 0.05 * -3.644193205997354 = 4.8177903397001325 (kept unwrapped, as in Gym)
  env.set_state(5.0, -3.0, obs);
  o = env.step(act(0.5f), obs);
  EXPECT_NEAR(o.reward, -2.546814532561569, test::tol::kShortChain);
  EXPECT_NEAR(env.theta_dot(), -3.644193205997354, test::tol::kShortChain);
  EXPECT_NEAR(env.theta(), 4.8177903397001325, test::tol::kShortChain);
}

TEST(Pendulum, RewardStaysWithinItsBoundsAndTheMinimumIsReached) {
  const double lowest = -(kPi * kPi + 0.1 * 64 + 0.001 * 4);  // -16.2736044
  EXPECT_NEAR(lowest, -16.27360440108936, test::tol::kLongChain);
  Pendulum env;
  Eigen::VectorXf obs(3);
  Rng rng(17);
  for (int episode = 0; episode < 50; ++episode) {
    env.reset(static_cast<std::uint64_t>(episode), obs);
    for (int k = 0; k < 200; ++k) {
      // Actions beyond the box and bang-bang ones, so that the speed clip is exercised.
      const double u = episode % 2 ? rng.uniform(-5, 5) : (k / 20 % 2 ? 2.0 : -2.0);
      const StepOutcome o = env.step(act(static_cast<float>(u)), obs);
      ASSERT_LE(o.reward, 0.0);
      ASSERT_GE(o.reward, lowest);
      ASSERT_LE(std::abs(env.theta_dot()), 8.0);
    }
  }
  // Hanging down at full speed with full torque is the worst step.
  env.set_state(kPi, 8.0, obs);
  EXPECT_NEAR(env.step(act(2.0f), obs).reward, lowest, test::tol::kLongChain);
  // Upright at rest with no torque pays nothing.
  env.set_state(0.0, 0.0, obs);
  EXPECT_EQ(env.step(act(0.0f), obs).reward, -0.0);
}

TEST(Pendulum, TruncatesAfter200StepsAndNeverTerminates) {
  Pendulum env;
  Eigen::VectorXf obs(3);
  env.reset(3, obs);
  for (int k = 1; k <= 199; ++k) {
    const StepOutcome o = env.step(act(1.0f), obs);
    ASSERT_FALSE(o.terminated);
    ASSERT_FALSE(o.truncated) << k;
  }
  StepOutcome o = env.step(act(1.0f), obs);
  EXPECT_TRUE(o.truncated);
  EXPECT_FALSE(o.terminated);
  EXPECT_TRUE(o.done());
  EXPECT_EQ(env.steps(), 200);
  // Like Gym's TimeLimit, stepping on keeps reporting truncation.
  o = env.step(act(1.0f), obs);
  EXPECT_TRUE(o.truncated);
  // The observation written on the truncating step is the real next state.
  EXPECT_EQ(obs(2), static_cast<float>(env.theta_dot()));
  env.reset(4, obs);
  EXPECT_EQ(env.steps(), 0);
  EXPECT_FALSE(env.step(act(0.0f), obs).truncated);
}

TEST(Pendulum, ResetIsDeterministicForASeedAndCoversGymsRanges) {
  Pendulum a, b;
  Eigen::VectorXf oa(3), ob(3);
  for (std::uint64_t seed : {0ull, 1ull, 12345ull}) {
    a.reset(seed, oa);
    b.reset(seed, ob);
    ASSERT_EQ(oa, ob);
    for (int k = 0; k < 200; ++k) {
      const StepOutcome ra = a.step(act(std::sin(0.1f * static_cast<float>(k))), oa);
      const StepOutcome rb = b.step(act(std::sin(0.1f * static_cast<float>(k))), ob);
      ASSERT_EQ(ra.reward, rb.reward);
      ASSERT_EQ(oa, ob);
    }
  }
  a.reset(1, oa);
  b.reset(2, ob);
  EXPECT_NE(oa, ob);
  // theta ~ U[-pi, pi): variance pi^2 / 3; theta_dot ~ U[-1, 1): variance 1 / 3.
  double m_th = 0, v_th = 0, v_dot = 0, lo = 10, hi = -10, lo_dot = 10, hi_dot = -10;
  const int n = 20000;
  for (int s = 0; s < n; ++s) {
    a.reset(static_cast<std::uint64_t>(s), oa);
    m_th += a.theta();
    v_th += a.theta() * a.theta();
    v_dot += a.theta_dot() * a.theta_dot();
    lo = std::min(lo, a.theta()), hi = std::max(hi, a.theta());
    lo_dot = std::min(lo_dot, a.theta_dot()), hi_dot = std::max(hi_dot, a.theta_dot());
    ASSERT_EQ(oa(0), static_cast<float>(std::cos(a.theta())));
    ASSERT_EQ(oa(1), static_cast<float>(std::sin(a.theta())));
    ASSERT_EQ(oa(2), static_cast<float>(a.theta_dot()));
  }
  EXPECT_NEAR(m_th / n, 0.0, 4 * kPi / std::sqrt(3.0 * n));
  // The relative standard error of a uniform variance estimate, several times over.
  constexpr double kVarianceTol = 0.03;
  EXPECT_NEAR(v_th / n / (kPi * kPi / 3), 1.0, kVarianceTol);
  EXPECT_NEAR(v_dot / n * 3, 1.0, kVarianceTol);
  EXPECT_GE(lo, -kPi);
  EXPECT_LT(hi, kPi);
  EXPECT_LT(lo, -3.1);
  EXPECT_GT(hi, 3.1);
  EXPECT_GE(lo_dot, -1.0);
  EXPECT_LT(hi_dot, 1.0);
}

TEST(Pendulum, NonFiniteActionEndsTheEpisodeFlagged) {
  Pendulum env;
  Eigen::VectorXf obs(3);
  env.reset(1, obs);
  const StepOutcome o = env.step(act(std::nanf("")), obs);
  EXPECT_TRUE(o.non_finite);
  EXPECT_TRUE(o.terminated);
  env.reset(1, obs);
  EXPECT_FALSE(env.step(act(1e30f), obs).non_finite) << "a huge but finite torque is just clipped";
}

TEST(Pendulum, StateSaveLoadResumesExactly) {
  Pendulum a;
  Eigen::VectorXf oa(3), ob(3);
  a.reset(8, oa);
  for (int k = 0; k < 57; ++k) a.step(act(0.3f), oa);
  ::auvplan::test::ByteStream ss;
  a.save_state(ss);
  Pendulum b;
  b.load_state(ss);
  EXPECT_EQ(b.theta(), a.theta());
  EXPECT_EQ(b.theta_dot(), a.theta_dot());
  EXPECT_EQ(b.steps(), 57);
  for (int k = 57; k < 200; ++k) {
    const StepOutcome ra = a.step(act(-0.7f), oa);
    const StepOutcome rb = b.step(act(-0.7f), ob);
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_EQ(ra.truncated, rb.truncated);
    ASSERT_EQ(oa, ob);
  }
  ::auvplan::test::ByteStream junk("not a pendulum");
  EXPECT_THROW(b.load_state(junk), IoError);
}

}  // namespace
}  // namespace auvplan::rl
