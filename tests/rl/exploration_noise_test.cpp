#include "auvplan/rl/exploration_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/rl/gaussian_noise.hpp"
#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"
#include "support/byte_stream.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

bool has_issue(const Issues& issues, const std::string& line) {
  for (const Issue& i : issues)
    if (i.path + ": " + i.message == line) return true;
  return false;
}

// Sample mean, variance and lag-1 autocorrelation of a series.
struct SeriesStats {
  double mean, var, lag1;
};
SeriesStats stats(const std::vector<double>& x) {
  const auto n = static_cast<double>(x.size());
  double m = 0;
  for (double v : x) m += v;
  m /= n;
  double var = 0, cov = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    var += (x[i] - m) * (x[i] - m);
    if (i + 1 < x.size()) cov += (x[i] - m) * (x[i + 1] - m);
  }
  return {m, var / n, cov / var};
}

TEST(NoiseParams, DefaultsAreValidAndEveryBadFieldIsNamed) {
  EXPECT_TRUE(validate(NoiseParams{}).empty());
  NoiseParams p;
  p.theta = -1;
  p.sigma = -0.5;
  p.mu = std::nan("");
  p.dt = 0;
  p.sigma_min = -1;
  p.decay = 1.5;
  p.decay_episodes = 0;
  const Issues issues = validate(p, "ddpg.noise");
  EXPECT_EQ(issues.size(), 7u) << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "ddpg.noise.theta: must be > 0, got -1")) << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "ddpg.noise.sigma: must be >= 0, got -0.5"))
      << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "ddpg.noise.dt: must be > 0, got 0")) << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "ddpg.noise.decay: must be in (0, 1], got 1.5"))
      << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "ddpg.noise.decay_episodes: must be >= 1, got 0"))
      << format_issues(issues);

  NoiseParams q;
  q.theta = 0.15;
  q.dt = 10;  // theta dt = 1.5: the recursion overshoots mu
  q.sigma = 0.1;
  q.sigma_min = 0.2;
  const Issues qi = validate(q);
  EXPECT_EQ(qi.size(), 2u) << format_issues(qi);
  EXPECT_TRUE(has_issue(qi, "noise.sigma_min: must be <= sigma (0.1), got 0.2"))
      << format_issues(qi);
}

TEST(NoiseParams, EnumStringsRoundTrip) {
  for (NoiseKind k : {NoiseKind::ornstein_uhlenbeck, NoiseKind::gaussian}) {
    NoiseKind out = k == NoiseKind::gaussian ? NoiseKind::ornstein_uhlenbeck : NoiseKind::gaussian;
    ASSERT_TRUE(parse_noise_kind(to_string(k), out));
    EXPECT_EQ(out, k);
  }
  for (NoiseSchedule s :
       {NoiseSchedule::constant, NoiseSchedule::exponential, NoiseSchedule::linear}) {
    NoiseSchedule out = NoiseSchedule::constant;
    ASSERT_TRUE(parse_noise_schedule(to_string(s), out));
    EXPECT_EQ(out, s);
  }
  NoiseKind k = NoiseKind::gaussian;
  EXPECT_FALSE(parse_noise_kind("ou", k));
  EXPECT_EQ(k, NoiseKind::gaussian);
}

TEST(ExplorationNoise, ConstructorRejectsBadParamsAndScale) {
  NoiseParams bad;
  bad.theta = -1;
  EXPECT_THROW(OrnsteinUhlenbeckNoise(bad, Eigen::VectorXd::Ones(2), 1), ConfigError);
  EXPECT_THROW(GaussianNoise(NoiseParams{}, Eigen::VectorXd(), 1), ConfigError);
  try {
    OrnsteinUhlenbeckNoise n(NoiseParams{}, Eigen::Vector3d(1, -2, 1), 1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.scale[1]: must be > 0, got -2"), std::string::npos)
        << e.what();
  }
}

TEST(ExplorationNoise, ScheduleGoldenValues) {
  NoiseParams p;
  p.sigma = 0.2;
  p.sigma_min = 0.05;
  p.schedule = NoiseSchedule::constant;
  EXPECT_EQ(scheduled_sigma(p, 0), 0.2);
  EXPECT_EQ(scheduled_sigma(p, 1000), 0.2);

  // Exponential, decay 0.9: 0.2, 0.18, 0.2 * 0.9^5 = 0.118098, then the floor
  // (0.2 * 0.9^14 = 0.04575 < 0.05).
  p.schedule = NoiseSchedule::exponential;
  p.decay = 0.9;
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 0), 0.2);
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 1), 0.18);
  EXPECT_NEAR(scheduled_sigma(p, 5), 0.118098, test::tol::kRoundoff);
  EXPECT_NEAR(scheduled_sigma(p, 13), 0.2 * std::pow(0.9, 13),
              test::tol::kRoundoff);  // 0.05083, above the floor
  EXPECT_EQ(scheduled_sigma(p, 14), 0.05);
  EXPECT_EQ(scheduled_sigma(p, 1 << 20), 0.05);

  // Linear over 10 episodes: 0.2 -> 0.05 in steps of 0.015.
  p.schedule = NoiseSchedule::linear;
  p.decay_episodes = 10;
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 0), 0.2);
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 5), 0.125);
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 10), 0.05);
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, 500), 0.05);
  EXPECT_DOUBLE_EQ(scheduled_sigma(p, -3), 0.2);
}

TEST(ExplorationNoise, SchedulesNeverIncreaseAndStayInRange) {
  Rng rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    NoiseParams p;
    p.schedule = trial % 2 ? NoiseSchedule::exponential : NoiseSchedule::linear;
    p.sigma = rng.uniform(0, 1);
    p.sigma_min = rng.uniform(0, p.sigma);
    p.decay = rng.uniform(0.5, 1.0);
    p.decay_episodes = 1 + static_cast<int>(rng.below(300));
    ASSERT_TRUE(validate(p).empty());
    double prev = scheduled_sigma(p, 0);
    EXPECT_EQ(prev, p.sigma);
    for (std::int64_t k = 1; k < 600; ++k) {
      const double s = scheduled_sigma(p, k);
      ASSERT_LE(s, prev);
      ASSERT_GE(s, p.sigma_min - 1e-15);
      prev = s;
    }
  }
}

TEST(OrnsteinUhlenbeckNoise, FirstStepsMatchTheRecursion) {
  NoiseParams p;
  p.mu = 0.3;
  p.theta = 0.15;
  p.sigma = 0.2;
  p.dt = 0.01;
  const Eigen::Vector2d scale(2.0, 0.5);
  OrnsteinUhlenbeckNoise ou(p, scale, 77);
  Eigen::VectorXf out(2);
  // x starts at mu; x1 = mu + 0.0015 (mu - mu) + 0.2 * 0.1 * n = 0.3 + 0.02 n,
  // with the normals n drawn in dimension order.
  Rng ref(77);
  double x0 = 0.3, x1 = 0.3;
  for (int k = 0; k < 3; ++k) {
    ou.sample(out);
    x0 += 0.15 * 0.01 * (0.3 - x0) + 0.2 * std::sqrt(0.01) * ref.normal();
    x1 += 0.15 * 0.01 * (0.3 - x1) + 0.2 * std::sqrt(0.01) * ref.normal();
    EXPECT_DOUBLE_EQ(ou.state()(0), x0);
    EXPECT_DOUBLE_EQ(ou.state()(1), x1);
    EXPECT_EQ(out(0), static_cast<float>(2.0 * ou.state()(0)));
    EXPECT_EQ(out(1), static_cast<float>(0.5 * ou.state()(1)));
  }
}

TEST(OrnsteinUhlenbeckNoise, WithoutDiffusionRevertsGeometricallyToMu) {
  NoiseParams p;
  p.sigma = 0.0;
  p.theta = 0.15;
  p.dt = 1.0;
  p.mu = 0.3;
  OrnsteinUhlenbeckNoise ou(p, Eigen::VectorXd::Ones(1), 1);
  ou.set_state(Eigen::VectorXd::Constant(1, 2.0));
  Eigen::VectorXf out(1);
  for (int k = 1; k <= 100; ++k) {
    ou.sample(out);
    // x_k - mu = (1 - theta dt)^k (x_0 - mu) = 0.85^k * 1.7
    ASSERT_NEAR(ou.state()(0) - 0.3, std::pow(0.85, k) * 1.7, test::tol::kLongChain) << k;
  }
}

TEST(OrnsteinUhlenbeckNoise, StationaryMomentsAreThoseOfTheDiscreteRecursion) {
  // dt = 1 (Lillicrap's setting) makes the discrete variance sigma^2 / (theta (2 - theta dt))
  // = 0.04 / (0.15 * 1.85) = 0.144144 clearly differ from the continuous sigma^2 / (2 theta)
  // = 0.133333, so the test tells them apart.
  NoiseParams p;
  p.theta = 0.15;
  p.sigma = 0.2;
  p.dt = 1.0;
  p.mu = 0.5;
  OrnsteinUhlenbeckNoise ou(p, Eigen::Vector2d(1.0, 2.0), 2023);
  const double var_discrete = 0.04 / (0.15 * 1.85);
  EXPECT_NEAR(ou.stationary_variance(), var_discrete, test::tol::kRoundoff);
  Eigen::VectorXf out(2);
  for (int k = 0; k < 2000; ++k) ou.sample(out);  // burn-in: 0.85^4000 ~ 0
  const int n = 400000;
  std::vector<double> a(n), b(n);
  double cross = 0;
  for (int k = 0; k < n; ++k) {
    ou.sample(out);
    a[static_cast<std::size_t>(k)] = ou.state()(0);
    b[static_cast<std::size_t>(k)] = out(1);
    cross += (ou.state()(0) - 0.5) * (ou.state()(1) - 0.5);
  }
  const SeriesStats sa = stats(a), sb = stats(b);
  // Standard error of the mean of an AR(1): sqrt(var (1 + a) / ((1 - a) n)) = 0.0015.
  EXPECT_NEAR(sa.mean, 0.5, 4 * 0.0015);
  // Variance estimate: relative standard error about sqrt(2 (1 + a^2) / ((1 - a^2) n)) = 0.8%.
  // About 4 relative standard errors of the variance estimate (0.8 %).
  constexpr double kVarianceTol = 0.035;
  EXPECT_NEAR(sa.var / var_discrete, 1.0, kVarianceTol);
  EXPECT_GT(std::abs(sa.var / (0.04 / 0.3) - 1.0), 0.04)
      << "should not match the continuous variance";
  constexpr double kLagTol = 0.01;  // the lag-1 autocorrelation estimate over 400000 samples
  EXPECT_NEAR(sa.lag1, 0.85, kLagTol);
  // The scaled output: mean scale * mu, variance scale^2 * var.
  EXPECT_NEAR(sb.mean, 1.0, 4 * 2 * 0.0015);
  EXPECT_NEAR(sb.var / (4 * var_discrete), 1.0, kVarianceTol);
  // Dimensions are independent processes.
  constexpr double kCrossTol = 0.03;  // the cross-correlation of two independent AR(1) series
  EXPECT_NEAR(cross / n / var_discrete, 0.0, kCrossTol);
}

TEST(OrnsteinUhlenbeckNoise, ResetRestartsAtMuWithScheduledSigmaAndKeepsTheStream) {
  NoiseParams p;
  p.mu = -0.2;
  p.schedule = NoiseSchedule::exponential;
  p.decay = 0.5;
  p.sigma_min = 0.01;
  OrnsteinUhlenbeckNoise ou(p, Eigen::VectorXd::Ones(3), 5);
  OrnsteinUhlenbeckNoise fresh(p, Eigen::VectorXd::Ones(3), 5);
  Eigen::VectorXf out(3), out_fresh(3);
  for (int k = 0; k < 10; ++k) ou.sample(out);
  EXPECT_NE(ou.state()(0), -0.2);
  ou.reset(3);
  EXPECT_EQ(ou.episode(), 3);
  EXPECT_DOUBLE_EQ(ou.sigma(), 0.2 * 0.125);
  EXPECT_EQ(ou.state(), Eigen::VectorXd::Constant(3, -0.2));
  // The random stream is not reseeded: the next step differs from a fresh noise's first.
  fresh.reset(3);
  ou.sample(out);
  fresh.sample(out_fresh);
  EXPECT_NE(out, out_fresh);
}

TEST(OrnsteinUhlenbeckNoise, IsDeterministicForASeed) {
  const NoiseParams p;
  OrnsteinUhlenbeckNoise a(p, Eigen::VectorXd::Ones(4), 31), b(p, Eigen::VectorXd::Ones(4), 31),
      c(p, Eigen::VectorXd::Ones(4), 32);
  Eigen::VectorXf xa(4), xb(4), xc(4);
  bool all_same_as_c = true;
  for (int k = 0; k < 1000; ++k) {
    if (k % 200 == 0) a.reset(k / 200), b.reset(k / 200), c.reset(k / 200);
    a.sample(xa);
    b.sample(xb);
    c.sample(xc);
    ASSERT_EQ(xa, xb) << k;
    all_same_as_c = all_same_as_c && xa == xc;
  }
  EXPECT_FALSE(all_same_as_c);
}

TEST(GaussianNoise, MomentsFirstDrawAndIndependence) {
  NoiseParams p;
  p.kind = NoiseKind::gaussian;
  p.sigma = 0.1;
  p.mu = 0.0;
  GaussianNoise g(p, Eigen::VectorXd::Constant(1, 2.0), 9);  // cleanrl: 0.1 * action scale 2
  Eigen::VectorXf out(1);
  Rng ref(9);
  g.sample(out);
  EXPECT_EQ(out(0), static_cast<float>(2.0 * (0.0 + 0.1 * ref.normal())));
  std::vector<double> x(200000);
  for (double& v : x) {
    g.sample(out);
    v = out(0);
  }
  const SeriesStats s = stats(x);
  EXPECT_NEAR(s.mean, 0.0, 4 * 0.2 / std::sqrt(200000.0));
  // About 6 relative standard errors (sqrt(2 / 200000) = 0.3 %).
  constexpr double kVarianceTol = 0.02;
  EXPECT_NEAR(s.var / 0.04, 1.0, kVarianceTol);
  constexpr double kLagTol = 0.01;  // about 4 standard errors of a white-noise lag-1 estimate
  EXPECT_NEAR(s.lag1, 0.0, kLagTol);
  g.reset(7);
  EXPECT_EQ(g.sigma(), 0.1);
}

TEST(ExplorationNoise, SaveLoadResumesBitExactly) {
  for (NoiseKind kind : {NoiseKind::ornstein_uhlenbeck, NoiseKind::gaussian}) {
    NoiseParams p;
    p.kind = kind;
    p.schedule = NoiseSchedule::linear;
    p.sigma_min = 0.05;
    const Eigen::Vector3d scale(1.0, 0.5, 3.0);
    std::unique_ptr<ExplorationNoise> a = make_exploration_noise(p, scale, 123);
    EXPECT_EQ(a->kind(), kind);
    Eigen::VectorXf out(3), out2(3);
    a->reset(4);
    // Three normals per step: after an odd number of draws the polar method holds a spare.
    for (int k = 0; k < 37; ++k) a->sample(out);
    ::auvplan::test::ByteStream ss;
    a->save(ss);
    std::vector<Eigen::VectorXf> expected;
    for (int k = 0; k < 50; ++k) {
      a->sample(out);
      expected.push_back(out);
    }
    std::unique_ptr<ExplorationNoise> b = make_exploration_noise(p, scale, 999);
    b->load(ss);
    EXPECT_EQ(b->episode(), 4);
    EXPECT_EQ(b->sigma(), scheduled_sigma(p, 4));
    for (int k = 0; k < 50; ++k) {
      b->sample(out2);
      ASSERT_EQ(
          std::memcmp(out2.data(), expected[static_cast<std::size_t>(k)].data(), 3 * sizeof(float)),
          0)
          << to_string(kind) << " step " << k;
    }
  }
}

TEST(ExplorationNoise, LoadRejectsAnotherKindSizeOrTruncation) {
  const NoiseParams p;
  OrnsteinUhlenbeckNoise ou(p, Eigen::VectorXd::Ones(2), 1);
  ::auvplan::test::ByteStream ss;
  ou.save(ss);
  const std::string bytes = ss.str();
  GaussianNoise g(p, Eigen::VectorXd::Ones(2), 1);
  ::auvplan::test::ByteStream s1(bytes);
  EXPECT_THROW(g.load(s1), IoError);
  OrnsteinUhlenbeckNoise ou3(p, Eigen::VectorXd::Ones(3), 1);
  ::auvplan::test::ByteStream s2(bytes);
  EXPECT_THROW(ou3.load(s2), IoError);
  OrnsteinUhlenbeckNoise ou2(p, Eigen::VectorXd::Ones(2), 1);
  ou2.set_state(Eigen::Vector2d(4, 5));
  ::auvplan::test::ByteStream s3(bytes.substr(0, bytes.size() - 12));
  try {
    ou2.load(s3);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ou2.state(), Eigen::Vector2d(4, 5)) << "a failed load changes nothing";
}

}  // namespace
}  // namespace auvplan::rl
