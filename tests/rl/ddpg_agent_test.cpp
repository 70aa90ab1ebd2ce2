#include "auvplan/rl/ddpg_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "rl/ddpg_test_util.hpp"
#include "support/byte_stream.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

using test::random_batch;
using test::same_bits;
using test::small_params;

constexpr int kObs = 5;

Eigen::VectorXd low() { return Eigen::Vector3d(-2.0, 0.0, -0.5); }
Eigen::VectorXd high() { return Eigen::Vector3d(2.0, 10.0, 1.5); }

// Feeds a few observations so the normaliser map is not the identity.
template <class Agent>
void warm_normalizer(Agent& agent, Rng& rng) {
  Eigen::VectorXf o(kObs);
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i < kObs; ++i) o[i] = static_cast<float>(rng.normal(0.5 * i, 1.0 + i));
    agent.observe(o);
  }
}

TEST(DdpgAgent, RejectsBadConfigWithEveryPath) {
  DdpgParams p = small_params();
  p.batch_size = 0;
  p.actor_hidden = {8, 0};
  p.tau = 1.5;
  p.noise.theta = -1;
  try {
    DdpgAgent agent(p, 0, low(), high());
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* s :
         {"ddpg.batch_size: must be in [1, 65536], got 0",
          "ddpg.actor_hidden[1]: must be >= 1, got 0", "ddpg.tau: must be in [0, 1], got 1.5",
          "ddpg.noise.theta: must be > 0, got -1", "ddpg.observation_size: must be >= 1, got 0"})
      EXPECT_NE(what.find(s), std::string::npos) << "missing '" << s << "' in:\n" << what;
  }
  Eigen::VectorXd bad_high = high();
  bad_high[1] = -1.0;
  EXPECT_THROW(DdpgAgent(small_params(), kObs, low(), bad_high), ConfigError);
}

TEST(DdpgAgent, DeterministicActionIsTheAffineImageOfTheActorAndMatchesThePolicy) {
  DdpgAgent agent(small_params(), kObs, low(), high());
  Rng rng(1);
  warm_normalizer(agent, rng);
  DdpgPolicy policy = agent.policy();
  Eigen::VectorXf obs(kObs), a(3), b(3), n(kObs);
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < kObs; ++i) obs[i] = static_cast<float>(rng.uniform(-3.0, 3.0));
    agent.act(obs, false, a);
    policy.act(obs, b);
    EXPECT_TRUE(same_bits(a, b)) << a.transpose() << " vs " << b.transpose();
    // a = c + h tanh-output, with the normalised observation as the actor's input.
    agent.normalizer().normalize(Eigen::Map<const Eigen::MatrixXf>(obs.data(), kObs, 1),
                                 Eigen::Map<Eigen::MatrixXf>(n.data(), kObs, 1));
    const Eigen::VectorXf u = agent.actor().infer(n);
    for (int i = 0; i < 3; ++i) {
      const double c = 0.5 * (high()[i] + low()[i]), h = 0.5 * (high()[i] - low()[i]);
      // The float action against its double recomputation, actions of order 1.
      constexpr double kFloatActionTol = 1e-5;
      EXPECT_NEAR(a[i], c + h * u[i], kFloatActionTol);
      EXPECT_GE(a[i], low()[i]);
      EXPECT_LE(a[i], high()[i]);
    }
  }
}

TEST(DdpgAgent, ExplorationNoiseIsClippedToTheBox) {
  DdpgParams p = small_params();
  p.noise.kind = NoiseKind::gaussian;
  p.noise.sigma = 5.0;  // most draws leave [-1, 1]
  DdpgAgent agent(p, kObs, low(), high());
  agent.begin_episode(0);
  Eigen::VectorXf obs = Eigen::VectorXf::Zero(kObs), a(3), det(3);
  agent.act(obs, false, det);
  int at_bound = 0, moved = 0;
  for (int k = 0; k < 200; ++k) {
    agent.act(obs, true, a);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(a[i], low()[i]);
      EXPECT_LE(a[i], high()[i]);
      at_bound +=
          (a[i] == static_cast<float>(low()[i]) || a[i] == static_cast<float>(high()[i])) ? 1 : 0;
      moved += a[i] != det[i] ? 1 : 0;
    }
  }
  EXPECT_GT(at_bound, 300);  // P(|N(0, 25)| > 1) = 0.84 per entry
  EXPECT_EQ(moved, 600);
  // sigma = 0: the exploring action is the deterministic one.
  p.noise.sigma = 0.0;
  DdpgAgent quiet(p, kObs, low(), high());
  quiet.act(obs, true, a);
  quiet.act(obs, false, det);
  EXPECT_TRUE(same_bits(a, det));
}

TEST(DdpgAgent, SoftUpdateWithTauZeroKeepsTheTargets) {
  DdpgParams p = small_params();
  p.tau = 0.0;
  DdpgAgent agent(p, kObs, low(), high());
  Rng rng(2);
  const Eigen::VectorXf actor_t0 = agent.actor_target().parameters();
  const Eigen::VectorXf critic_t0 = agent.critic_target().parameters();
  const Eigen::VectorXf actor0 = agent.actor().parameters();
  for (int k = 0; k < 5; ++k)
    ASSERT_EQ(agent.update(random_batch(kObs, low(), high(), 8, rng)).status, UpdateStatus::ok);
  EXPECT_TRUE(same_bits(agent.actor_target().parameters(), actor_t0));
  EXPECT_TRUE(same_bits(agent.critic_target().parameters(), critic_t0));
  EXPECT_FALSE(same_bits(agent.actor().parameters(), actor0)) << "the online actor must have moved";
}

TEST(DdpgAgent, SoftUpdateWithTauOneCopiesTheOnlineNetworks) {
  DdpgParams p = small_params();
  p.tau = 1.0;
  DdpgAgent agent(p, kObs, low(), high());
  Rng rng(3);
  const Eigen::VectorXf actor_t0 = agent.actor_target().parameters();
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(agent.update(random_batch(kObs, low(), high(), 8, rng)).status, UpdateStatus::ok);
    EXPECT_TRUE(same_bits(agent.actor_target().parameters(), agent.actor().parameters()));
    EXPECT_TRUE(same_bits(agent.critic_target().parameters(), agent.critic().parameters()));
  }
  EXPECT_FALSE(same_bits(agent.actor_target().parameters(), actor_t0));
}

TEST(DdpgAgent, SoftUpdateIsThePolyakAverage) {
  // One step with tau = 0.25 from identical online/target parameters p0 gives
  // target = 0.25 p1 + 0.75 p0 (32)-(33).
  DdpgParams p = small_params();
  p.tau = 0.25;
  DdpgAgent agent(p, kObs, low(), high());
  Rng rng(4);
  const Eigen::VectorXf c0 = agent.critic().parameters();
  ASSERT_EQ(agent.update(random_batch(kObs, low(), high(), 8, rng)).status, UpdateStatus::ok);
  const Eigen::VectorXf expected = 0.25f * agent.critic().parameters() + 0.75f * c0;
  // One float blend of parameters below 1: about one FLT_EPSILON.
  constexpr double kBlendRounding = 1e-7;
  EXPECT_LT((agent.critic_target().parameters() - expected).cwiseAbs().maxCoeff(), kBlendRounding);
}

TEST(DdpgAgent, TargetsBootstrapOnlyForNonTerminalTransitions) {
  DdpgParams p = small_params();
  p.gamma = 0.9;
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(5);
  warm_normalizer(agent, rng);
  Batch batch = random_batch(kObs, low(), high(), 6, rng, 0.0);
  // The same (s, a, r, s') once as terminated (d = 1) and once as truncated (d = 0).
  Batch terminal = batch;
  terminal.done.setOnes();
  Eigen::MatrixXd y_trunc(1, 6), y_term(1, 6);
  agent.compute_targets(batch, y_trunc);
  agent.compute_targets(terminal, y_term);
  // Independent evaluation of Q'(n(s'), pi'(n(s'))).
  Eigen::MatrixXd s2 = batch.next_obs.cast<double>(), n2(kObs, 6);
  agent.normalizer().normalize(s2, n2);
  Eigen::MatrixXd in(kObs + 3, 6);
  for (int j = 0; j < 6; ++j) {
    in.col(j).head(kObs) = n2.col(j);
    in.col(j).tail(3) = agent.actor_target().infer(n2.col(j));
  }
  for (int j = 0; j < 6; ++j) {
    const double r = batch.reward(0, j);
    const double q2 = agent.critic_target().infer(in.col(j))[0];
    EXPECT_EQ(y_term(0, j), r) << "a terminal transition's target is its reward";
    EXPECT_NEAR(y_trunc(0, j), r + 0.9 * q2, auvplan::test::tol::kDouble);
    EXPECT_GT(std::abs(y_trunc(0, j) - y_term(0, j)), 1e-4);
  }
}

TEST(DdpgAgent, CriticSeesStoredActionsInActorUnits) {
  // gamma = 0 gives y = r, so the critic loss is mean (Q(n(s), (a - c) / h) - r)^2.
  DdpgParams p = small_params();
  p.gamma = 0.0;
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(6);
  warm_normalizer(agent, rng);
  const Batch batch = random_batch(kObs, low(), high(), 7, rng);
  const double loss = agent.critic_loss_and_gradient(batch, nullptr);
  Eigen::MatrixXd s = batch.obs.cast<double>(), n(kObs, 7);
  agent.normalizer().normalize(s, n);
  double expected = 0.0;
  for (int j = 0; j < 7; ++j) {
    Eigen::VectorXd x(kObs + 3);
    x.head(kObs) = n.col(j);
    for (int i = 0; i < 3; ++i) {
      const double c = 0.5 * (high()[i] + low()[i]), h = 0.5 * (high()[i] - low()[i]);
      x[kObs + i] = (batch.action(i, j) - c) / h;
      EXPECT_LE(std::abs(x[kObs + i]), 1.0 + 1e-6);
    }
    const double e = agent.critic().infer(x)[0] - batch.reward(0, j);
    expected += e * e / 7.0;
  }
  EXPECT_NEAR(loss, expected, 1e-6 * expected);
}

TEST(DdpgAgent, CriticGradientMatchesCentralDifferences) {
  DdpgParams p = small_params();
  p.critic_hidden = {7, 5};
  p.actor_hidden = {6, 4};
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(7);
  warm_normalizer(agent, rng);
  const Batch batch = random_batch(kObs, low(), high(), 9, rng);
  Eigen::VectorXd grad = agent.critic().zero_gradient();
  agent.critic_loss_and_gradient(batch, &grad);
  const Eigen::VectorXd w0 = agent.critic().parameters();
  const Eigen::VectorXd fd = auvplan::test::central_gradient(
      [&](const Eigen::VectorXd& w) {
        agent.mutable_critic().set_parameters(w);
        return agent.critic_loss_and_gradient(batch, nullptr);
      },
      w0, 1e-6);
  agent.mutable_critic().set_parameters(w0);
  ASSERT_GT(grad.norm(), 1e-3);
  EXPECT_LT((grad - fd).norm() / grad.norm(), auvplan::test::tol::kFiniteDifference);
  // Elementwise, relative to max(1, |g|): tighter than the normwise bound above.
  constexpr double kElementwiseFd = 1e-7;
  EXPECT_LT(auvplan::test::rel_error(grad, fd), kElementwiseFd);
}

TEST(DdpgAgent, ActorGradientMatchesCentralDifferences) {
  DdpgParams p = small_params();
  p.critic_hidden = {7, 5};
  p.actor_hidden = {6, 4};
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(8);
  warm_normalizer(agent, rng);
  const Batch batch = random_batch(kObs, low(), high(), 9, rng);
  Eigen::VectorXd grad = agent.actor().zero_gradient();
  agent.actor_loss_and_gradient(batch, &grad);
  const Eigen::VectorXd th0 = agent.actor().parameters();
  const Eigen::VectorXd fd = auvplan::test::central_gradient(
      [&](const Eigen::VectorXd& th) {
        agent.mutable_actor().set_parameters(th);
        return agent.actor_loss_and_gradient(batch, nullptr);
      },
      th0, 1e-6);
  agent.mutable_actor().set_parameters(th0);
  ASSERT_GT(grad.norm(), 1e-4);
  EXPECT_LT((grad - fd).norm() / grad.norm(), auvplan::test::tol::kFiniteDifference);
  // The actor step must not touch the critic.
  const Eigen::VectorXd w0 = agent.critic().parameters();
  agent.actor_loss_and_gradient(batch, &grad);
  EXPECT_TRUE(same_bits(agent.critic().parameters(), w0));
}

TEST(DdpgAgent, FloatAndDoubleAgentsAgreeOnTheFirstUpdate) {
  // Same seed: the float agent's step is the double one's to float rounding.
  const DdpgParams p = small_params();
  DdpgAgent f(p, kObs, low(), high());
  DdpgAgentD d(p, kObs, low(), high());
  Rng rng(9);
  const Batch batch = random_batch(kObs, low(), high(), 8, rng);
  const DdpgUpdateResult rf = f.update(batch), rd = d.update(batch);
  EXPECT_NEAR(rf.critic_loss, rd.critic_loss, 1e-5 * std::abs(rd.critic_loss) + 1e-7);
  EXPECT_NEAR(rf.actor_loss, rd.actor_loss, 1e-5 * std::abs(rd.actor_loss) + 1e-7);
  EXPECT_LT((f.actor().parameters().cast<double>() - d.actor().parameters()).cwiseAbs().maxCoeff(),
            auvplan::test::tol::kFloatRelativeLong);
  EXPECT_LT(
      (f.critic().parameters().cast<double>() - d.critic().parameters()).cwiseAbs().maxCoeff(),
      auvplan::test::tol::kFloatRelativeLong);
}

TEST(DdpgAgent, SeededUpdatesAreBitIdentical) {
  const DdpgParams p = small_params(11);
  DdpgAgent a(p, kObs, low(), high()), b(p, kObs, low(), high());
  Rng ra(12), rb(12);
  for (int k = 0; k < 30; ++k) {
    const DdpgUpdateResult x = a.update(random_batch(kObs, low(), high(), 8, ra));
    const DdpgUpdateResult y = b.update(random_batch(kObs, low(), high(), 8, rb));
    ASSERT_EQ(x.critic_loss, y.critic_loss) << "update " << k;
    ASSERT_EQ(x.actor_loss, y.actor_loss) << "update " << k;
  }
  EXPECT_TRUE(same_bits(a.actor().parameters(), b.actor().parameters()));
  EXPECT_TRUE(same_bits(a.critic().parameters(), b.critic().parameters()));
  EXPECT_TRUE(same_bits(a.actor_target().parameters(), b.actor_target().parameters()));
  EXPECT_TRUE(same_bits(a.critic_target().parameters(), b.critic_target().parameters()));
  EXPECT_TRUE(
      same_bits(a.critic_optimizer().second_moment(), b.critic_optimizer().second_moment()));
  // Another seed gives other initial weights.
  DdpgAgent c(small_params(12), kObs, low(), high());
  EXPECT_FALSE(
      same_bits(c.actor().parameters(), DdpgAgent(p, kObs, low(), high()).actor().parameters()));
}

TEST(DdpgAgent, RepeatedStepsFitTheRewardWhenGammaIsZero) {
  // y = r: the critic regresses r on (s, a); 300 Adam steps on one batch must cut the
  // loss by far more than 10x (it starts near mean r^2 = 1/3, Q being ~0).
  DdpgParams p = small_params();
  p.gamma = 0.0;
  p.critic_lr = 3e-3;
  DdpgAgent agent(p, kObs, low(), high());
  Rng rng(13);
  const Batch batch = random_batch(kObs, low(), high(), 8, rng);
  const double first = agent.update(batch).critic_loss;
  double last = first;
  for (int k = 0; k < 300; ++k) last = agent.update(batch).critic_loss;
  EXPECT_GT(first, 0.05);
  EXPECT_LT(last, first / 30.0) << first << " -> " << last;
}

TEST(DdpgAgent, ActorStepRaisesQ) {
  // With the critic frozen (lr tiny) the actor ascends Q(s, pi(s)): -L_pi grows.
  DdpgParams p = small_params();
  p.critic_lr = 1e-12;
  p.actor_lr = 1e-2;
  DdpgAgent agent(p, kObs, low(), high());
  Rng rng(14);
  const Batch batch = random_batch(kObs, low(), high(), 8, rng);
  const double before = agent.actor_loss_and_gradient(batch, nullptr);
  for (int k = 0; k < 50; ++k) agent.update(batch);
  const double after = agent.actor_loss_and_gradient(batch, nullptr);
  EXPECT_LT(after, before - 1e-3) << before << " -> " << after;
}

TEST(DdpgAgent, NonFiniteParametersAreReportedAndNothingIsStepped) {
  DdpgAgent agent(small_params(), kObs, low(), high());
  Rng rng(15);
  agent.mutable_critic().mutable_parameters()[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(agent.parameters_finite());
  const Eigen::VectorXf actor0 = agent.actor().parameters();
  const DdpgUpdateResult r = agent.update(random_batch(kObs, low(), high(), 8, rng));
  EXPECT_EQ(r.status, UpdateStatus::non_finite);
  EXPECT_TRUE(same_bits(agent.actor().parameters(), actor0));
  EXPECT_EQ(agent.critic_optimizer().step_count(), 0);
}

TEST(DdpgAgent, SaveLoadResumesBitForBit) {
  DdpgParams p = small_params();
  p.noise.kind = NoiseKind::ornstein_uhlenbeck;
  DdpgAgent a(p, kObs, low(), high());
  Rng rng(16);
  warm_normalizer(a, rng);
  for (int k = 0; k < 5; ++k) a.update(random_batch(kObs, low(), high(), 8, rng));
  Eigen::VectorXf obs = Eigen::VectorXf::Constant(kObs, 0.3f), act(3);
  a.begin_episode(2);
  a.act(obs, true, act);
  ::auvplan::test::ByteStream ss;
  a.save(ss);
  DdpgAgent b(p, kObs, low(), high());
  b.load(ss);
  Rng r1 = rng, r2 = rng;
  Eigen::VectorXf x(3), y(3);
  for (int k = 0; k < 5; ++k) {
    a.observe(obs);
    b.observe(obs);
    a.update(random_batch(kObs, low(), high(), 8, r1));
    b.update(random_batch(kObs, low(), high(), 8, r2));
    a.act(obs, true, x);
    b.act(obs, true, y);
    ASSERT_TRUE(same_bits(x, y)) << "step " << k;
  }
  EXPECT_TRUE(same_bits(a.actor().parameters(), b.actor().parameters()));
  EXPECT_TRUE(same_bits(a.critic_target().parameters(), b.critic_target().parameters()));
  EXPECT_EQ(a.normalizer().count(), b.normalizer().count());
  // A checkpoint of other network sizes is refused.
  DdpgParams q = p;
  q.actor_hidden = {16, 13};
  DdpgAgent c(q, kObs, low(), high());
  ::auvplan::test::ByteStream again;
  a.save(again);
  EXPECT_THROW(c.load(again), IoError);
}

TEST(DdpgAgent, TwinCriticTargetsTakeTheSmallerTargetValue) {
  DdpgParams p = small_params();
  p.gamma = 0.9;
  p.twin_critics = true;
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(7);
  warm_normalizer(agent, rng);
  // Two independently initialised critics disagree, so the min is a real choice.
  EXPECT_FALSE(same_bits(agent.critic().parameters(), agent.critic2().parameters()));
  Batch batch = random_batch(kObs, low(), high(), 8, rng, 0.0);
  Eigen::MatrixXd y(1, 8);
  agent.compute_targets(batch, y);
  Eigen::MatrixXd s2 = batch.next_obs.cast<double>(), n2(kObs, 8);
  agent.normalizer().normalize(s2, n2);
  int first_smaller = 0;
  for (int j = 0; j < 8; ++j) {
    Eigen::VectorXd in(kObs + 3);
    in.head(kObs) = n2.col(j);
    in.tail(3) = agent.actor_target().infer(n2.col(j));
    const double q1 = agent.critic_target().infer(in)[0], q2 = agent.critic2_target().infer(in)[0];
    EXPECT_NEAR(y(0, j), batch.reward(0, j) + 0.9 * std::min(q1, q2), auvplan::test::tol::kDouble);
    first_smaller += q1 < q2 ? 1 : 0;
  }
  // Which one is smaller depends on the draw; the min must hold either way.
  SUCCEED() << "critic 1 smaller in " << first_smaller << " of 8 columns";
}

TEST(DdpgAgent, PolicyDelaySkipsActorStepsAndTwinAgentsResumeBitForBit) {
  DdpgParams p = small_params();
  p.twin_critics = true;
  p.policy_delay = 2;
  DdpgAgent a(p, kObs, low(), high());
  Rng rng(21);
  warm_normalizer(a, rng);
  const Eigen::VectorXf before = a.actor().parameters();
  const DdpgUpdateResult first = a.update(random_batch(kObs, low(), high(), 8, rng));
  EXPECT_TRUE(std::isnan(first.actor_loss));
  EXPECT_TRUE(same_bits(a.actor().parameters(), before)) << "step 1 of 2 leaves the actor alone";
  const DdpgUpdateResult second = a.update(random_batch(kObs, low(), high(), 8, rng));
  EXPECT_TRUE(std::isfinite(second.actor_loss));
  EXPECT_FALSE(same_bits(a.actor().parameters(), before));
  a.update(random_batch(kObs, low(), high(), 8, rng));  // odd count: the next step is an actor step
  ::auvplan::test::ByteStream ss;
  a.save(ss);
  DdpgAgent b(p, kObs, low(), high());
  b.load(ss);
  Rng r1 = rng, r2 = rng;
  for (int k = 0; k < 4; ++k) {
    const DdpgUpdateResult x = a.update(random_batch(kObs, low(), high(), 8, r1));
    const DdpgUpdateResult y = b.update(random_batch(kObs, low(), high(), 8, r2));
    EXPECT_EQ(std::isnan(x.actor_loss), std::isnan(y.actor_loss)) << k;
  }
  EXPECT_TRUE(same_bits(a.actor().parameters(), b.actor().parameters()));
  EXPECT_TRUE(same_bits(a.critic2().parameters(), b.critic2().parameters()));
  EXPECT_TRUE(same_bits(a.critic2_target().parameters(), b.critic2_target().parameters()));
}

TEST(DdpgAgent, TargetSmoothingMovesTheTargetActionByAtMostTheClipInsideTheBox) {
  DdpgParams p = small_params();
  p.gamma = 0.9;
  p.twin_critics = true;
  p.target_noise = 0.3;
  p.target_noise_clip = 0.1;
  DdpgAgentD agent(p, kObs, low(), high());
  Rng rng(5);
  warm_normalizer(agent, rng);
  Batch batch = random_batch(kObs, low(), high(), 8, rng, 0.0);
  Eigen::MatrixXd y(1, 8), y_again(1, 8);
  agent.compute_targets(batch, y);
  agent.compute_targets(batch, y_again);
  EXPECT_FALSE(same_bits(y, y_again)) << "each pass draws new smoothing noise";
  Eigen::MatrixXd s2 = batch.next_obs.cast<double>(), n2(kObs, 8);
  agent.normalizer().normalize(s2, n2);
  for (int j = 0; j < 8; ++j) {
    // y lies between the bounds the target can take over every action within the clip.
    const Eigen::VectorXd a = agent.actor_target().infer(n2.col(j));
    double lo = 1e300, hi = -1e300;
    for (int corner = 0; corner < 27; ++corner) {
      Eigen::VectorXd in(kObs + 3);
      in.head(kObs) = n2.col(j);
      for (int i = 0, c = corner; i < 3; ++i, c /= 3)
        in(kObs + i) = std::clamp(a(i) + 0.1 * (c % 3 - 1), -1.0, 1.0);
      const double q =
          std::min(agent.critic_target().infer(in)[0], agent.critic2_target().infer(in)[0]);
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
    // The critics are smooth at this scale: a margin covers the curvature between corners.
    const double margin = 0.2 * (hi - lo) + 1e-9;
    EXPECT_GE(y(0, j), batch.reward(0, j) + 0.9 * lo - margin) << j;
    EXPECT_LE(y(0, j), batch.reward(0, j) + 0.9 * hi + margin) << j;
  }
  // The smoothing stream is part of the agent's state: a reloaded agent continues it.
  ::auvplan::test::ByteStream ss;
  agent.save(ss);
  DdpgAgentD other(p, kObs, low(), high());
  other.load(ss);
  Eigen::MatrixXd ya(1, 8), yb(1, 8);
  agent.compute_targets(batch, ya);
  other.compute_targets(batch, yb);
  EXPECT_TRUE(same_bits(ya, yb));
  DdpgParams bad = p;
  bad.target_noise = -1;
  bad.target_noise_clip = 0;
  EXPECT_EQ(validate(bad).size(), 2u);
}

}  // namespace
}  // namespace auvplan::rl
