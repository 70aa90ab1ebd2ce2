#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "channel/synthetic.hpp"
#include "support/numeric.hpp"
#include "support/paper.hpp"
#include "support/tolerance.hpp"

namespace auvplan::channel {
namespace {

using test::kPaperBuoys;

std::vector<SnrMeasurement> survey(const Channel& ch, Rng& rng, int per_buoy) {
  std::vector<SnrMeasurement> out;
  for (int i = 0; i < per_buoy; ++i) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    for (int j = 0; j < ch.num_buoys(); ++j) out.push_back({j, x, ch.true_snr_db(x, j, &rng)});
  }
  return out;
}

TEST(MultiBuoyPredictor, PredictMaxIsTheMaximumOfPredictAll) {
  const Channel ch(ChannelParams{}, kPaperBuoys, 1);
  Rng rng(1);
  MultiBuoyPredictor mp(PredictorParams{}, kPaperBuoys, 64);
  mp.fit(survey(ch, rng, 20));
  std::array<double, 3> all{};
  for (int i = 0; i < 50; ++i) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    mp.predict_all(x, all);
    const SnrMax best = mp.predict_max(x);
    const auto it = std::max_element(all.begin(), all.end());
    EXPECT_EQ(best.snr_db, *it);
    EXPECT_EQ(best.buoy, static_cast<int>(it - all.begin()));
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(all[static_cast<std::size_t>(j)], mp.predictor(j).predict_mean(x));
  }
}

TEST(MultiBuoyPredictor, SharedThetaIsThePooledGlsEstimate) {
  const Channel ch(ChannelParams{}, kPaperBuoys, 2);
  Rng rng(2);
  const std::vector<SnrMeasurement> s = survey(ch, rng, 15);
  PredictorParams p;
  MultiBuoyPredictor mp(p, kPaperBuoys, 16);
  mp.fit(s);
  // Block-diagonal Omega: pooled normal equations are the sums of per-buoy dense ones.
  Mat2 a = Mat2::Zero();
  Vec2 c = Vec2::Zero();
  for (int j = 0; j < 3; ++j) {
    test::Data d;
    for (const SnrMeasurement& m : s)
      if (m.buoy == j) {
        d.pos.push_back(m.pos);
        d.snr.push_back(m.snr_db);
      }
    const test::DenseKriging ref(d, kPaperBuoys[static_cast<std::size_t>(j)], p.hyper, p.epsilon_db,
                                 mp.predictor(j).diagnostics().jitter);
    a += ref.a;
    c += ref.hmat.transpose() * ref.omega_inv * ref.z;
  }
  const Vec2 theta = a.inverse() * c;
  EXPECT_LT(auvplan::test::rel_error(mp.theta(), theta), auvplan::test::tol::kAccumulated);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(mp.predictor(j).theta(), mp.theta());
  // The paper's channel has theta = [-50, 3.95]; 45 measurements per buoy get close.
  constexpr double kFitSpread = 0.6;  // the spread of a 45-per-buoy fit around the true exponent
  EXPECT_NEAR(mp.theta()(1), 3.95, kFitSpread);
}

TEST(MultiBuoyPredictor, IncrementalEqualsFromScratchWithSharedAndSeparateTheta) {
  const Channel ch(ChannelParams{}, kPaperBuoys, 3);
  for (bool share : {true, false}) {
    Rng rng(3);
    const std::vector<SnrMeasurement> s = survey(ch, rng, 30);
    PredictorParams p;
    p.share_theta = share;
    MultiBuoyPredictor inc(p, kPaperBuoys, 32), full(p, kPaperBuoys, 32);
    inc.fit(std::span(s).first(15));
    for (std::size_t i = 15; i < s.size(); ++i)
      ASSERT_EQ(inc.add_measurement(s[i]), AddStatus::added);
    full.fit(s);
    for (int j = 0; j < 3; ++j)
      EXPECT_LT(auvplan::test::rel_error(inc.predictor(j).theta(), full.predictor(j).theta()),
                auvplan::test::tol::kAccumulated);
    for (int i = 0; i < 20; ++i) {
      const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
      EXPECT_NEAR(inc.predict_max(x).snr_db, full.predict_max(x).snr_db,
                  auvplan::test::tol::kAccumulated);
    }
    // A sum of ~90 log terms of order 10, so kAccumulated scaled by the sum.
    constexpr double kLogLikelihoodTol = 1e-8;
    EXPECT_NEAR(inc.log_likelihood(), full.log_likelihood(), kLogLikelihoodTol);
    if (!share) {
      EXPECT_NE(full.predictor(0).theta(), full.predictor(1).theta());
    }
  }
}

TEST(MultiBuoyPredictor, PooledThetaNeedsTwoRangesOverallSeparateNeedsThemPerBuoy) {
  // Buoy 0 gets one range only, buoy 1 two ranges.
  const std::vector<Vec3> buoys = {Vec3(0, 0, 0), Vec3(10, 0, 0)};
  const std::vector<SnrMeasurement> s = {{0, Vec3(0, 0, -2), 40.0},
                                         {0, Vec3(2, 0, 0), 39.0},
                                         {1, Vec3(10, 0, -1), 50.0},
                                         {1, Vec3(10, 0, -4), 26.0}};
  PredictorParams p;
  MultiBuoyPredictor shared(p, buoys, 4);
  EXPECT_NO_THROW(shared.fit(s));
  p.share_theta = false;
  MultiBuoyPredictor separate(p, buoys, 4);
  try {
    separate.fit(s);
    FAIL() << "expected auvplan::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("distinct ranges"), std::string::npos) << e.what();
  }
  const std::vector<SnrMeasurement> bad = {{2, Vec3(0, 0, -1), 1.0}};
  try {
    shared.fit(bad);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("survey[0].buoy"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MultiBuoyPredictor(PredictorParams{}, {}, 4), ConfigError);
}

TEST(MultiBuoyPredictor, SharedHyperparameterFitUsesAllBuoys) {
  const Channel ch(ChannelParams{}, kPaperBuoys, 4);
  Rng rng(4);
  PredictorParams p;
  p.hyper = {1.5, 0.7, 2.0};
  MultiBuoyPredictor mp(p, kPaperBuoys, 64);
  mp.fit(survey(ch, rng, 40));
  HyperFitOptions o;
  o.multistarts = 1;
  const HyperFitResult r = mp.fit_hyperparameters(o);
  EXPECT_GT(r.log_likelihood, r.initial_log_likelihood);
  EXPECT_NEAR(mp.log_likelihood(), r.log_likelihood, auvplan::test::tol::kAccumulated);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(mp.predictor(j).hyperparameters().correlation_length, r.hyper.correlation_length);
    EXPECT_EQ(mp.predictor(j).theta(), r.theta);
  }
}

TEST(MultiBuoyPredictor, PaperScenarioStartsDisconnected) {
  // With the paper's theta* and no survey (fixed trend): SNR_max(start) = 18.8 dB < 25 dB.
  PredictorParams p;
  p.trend = TrendMode::fixed;
  MultiBuoyPredictor mp(p, kPaperBuoys, 8);
  mp.fit({});
  const SnrMax s = mp.predict_max(Vec3(0, 0, -3));
  EXPECT_EQ(s.buoy, 0);
  EXPECT_NEAR(s.snr_db, 18.799274, auvplan::test::tol::kQuoted6Decimals);
  EXPECT_NEAR(mp.predict_max(Vec3(10, 9.5, -1)).snr_db, 50.0, auvplan::test::tol::kDouble);
}

}  // namespace
}  // namespace auvplan::channel
