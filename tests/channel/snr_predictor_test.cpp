#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/snr_predictor.hpp"
#include "channel/synthetic.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::channel {
namespace {

using test::Data;
using test::DenseKriging;

const Vec3 kBuoy(5, 5, 0);
const Vec3 kLo(0, 0, -3), kHi(10, 10, 0);

Data channel_data(const Channel& ch, Rng& rng, int n) {
  Data d{test::uniform_box(rng, n, kLo, kHi), {}};
  for (const Vec3& x : d.pos) d.snr.push_back(ch.true_snr_db(x, 0, &rng));
  return d;
}

TEST(SnrPredictor, LeastSquaresRecoversThetaExactlyWithoutFading) {
  // Noise-free data on the model itself: y = theta0 + theta1 h2(x) - epsilon.
  const Vec2 truth(-47.0, 3.2);
  Rng rng(1);
  Data d{test::uniform_box(rng, 30, kLo, kHi), {}};
  for (const Vec3& x : d.pos) d.snr.push_back(truth(0) + truth(1) * test::h2(x, kBuoy) + 100.0);
  for (TrendMode mode : {TrendMode::gls, TrendMode::ols}) {
    PredictorParams p;
    p.trend = mode;
    SnrPredictor pred(p, kBuoy, 64);
    pred.fit(d.pos, d.snr);
    EXPECT_NEAR(pred.theta()(0), truth(0), auvplan::test::tol::kAccumulated) << to_string(mode);
    EXPECT_NEAR(pred.theta()(1), truth(1), auvplan::test::tol::kAccumulated) << to_string(mode);
    // Residuals are zero, so the kriging correction vanishes and the prediction is the trend.
    for (int i = 0; i < 10; ++i) {
      const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
      EXPECT_NEAR(pred.predict_mean(x), truth(0) + truth(1) * test::h2(x, kBuoy) + 100.0,
                  auvplan::test::tol::kAccumulated);
    }
  }
}

TEST(SnrPredictor, PaperThetaInFixedModeGivesFiftyMinus39point5Log10D) {
  PredictorParams p;
  p.trend = TrendMode::fixed;  // theta* = [-50, 3.95], epsilon = -100
  SnrPredictor pred(p, Vec3(5, 2, 0), 16);
  pred.fit({}, {});  // an empty survey is fine when theta is known
  EXPECT_NEAR(pred.predict_mean(Vec3(0, 0, -3)), 50.0 - 39.5 * std::log10(std::sqrt(38.0)),
              auvplan::test::tol::kDouble);
  EXPECT_NEAR(pred.predict_mean(Vec3(0, 0, -3)), 18.799274, auvplan::test::tol::kQuoted6Decimals);
  const SnrPrediction pr = pred.predict(Vec3(0, 0, -3));
  EXPECT_DOUBLE_EQ(pr.latent_variance_db2, 3.3419 * 3.3419);  // prior variance: no data
  EXPECT_DOUBLE_EQ(pr.variance_db2, 3.3419 * 3.3419 + 1.0);
  // Zero range: h uses d = 0.1 m, 50 + 39.5.
  EXPECT_NEAR(pred.predict_mean(Vec3(5, 2, 0)), 89.5, auvplan::test::tol::kDouble);
}

TEST(SnrPredictor, OneMeasurementSimpleKrigingClosedForm) {
  // Fixed theta, one measurement (x1, y1): with rho = exp(-|x - x1| / L) and
  // c = s^2 + m^2 + jitter,  mean = trend(x) + s^2 rho (y1 - trend(x1)) / c,
  // latent variance = s^2 - s^4 rho^2 / c.
  PredictorParams p;
  p.trend = TrendMode::fixed;
  p.hyper = {3.0, 2.0, 1.5};
  SnrPredictor pred(p, kBuoy, 4);
  const Vec3 x1(1, 2, -1);
  const double y1 = 20.0;
  const std::vector<Vec3> pos = {x1};
  const std::vector<double> snr = {y1};
  pred.fit(pos, snr);
  const double s2 = 9.0, c = 9.0 + 2.25 + pred.diagnostics().jitter;
  const Vec3 x(2, 4, -2);
  const double rho = std::exp(-(x - x1).norm() / 2.0);
  const double mean = pred.trend_db(x) + s2 * rho * (y1 - pred.trend_db(x1)) / c;
  const SnrPrediction pr = pred.predict(x);
  EXPECT_NEAR(pr.mean_db, mean, auvplan::test::tol::kDouble);
  EXPECT_NEAR(pred.predict_mean(x), mean, auvplan::test::tol::kDouble);
  EXPECT_NEAR(pr.latent_variance_db2, s2 - s2 * s2 * rho * rho / c, auvplan::test::tol::kDouble);
  EXPECT_NEAR(pr.variance_db2, pr.latent_variance_db2 + 2.25, auvplan::test::tol::kDouble);
}

TEST(SnrPredictor, MatchesDenseUniversalKrigingAndReml) {
  const ChannelParams cp;
  const Channel ch(cp, {kBuoy}, 5);
  Rng rng(2);
  const Data d = channel_data(ch, rng, 40);
  PredictorParams p;
  p.hyper = {3.0, 1.7, 0.8};
  SnrPredictor pred(p, kBuoy, 40);
  pred.fit(d.pos, d.snr);
  const DenseKriging ref(d, kBuoy, p.hyper, p.epsilon_db, pred.diagnostics().jitter);
  EXPECT_LT(auvplan::test::rel_error(pred.theta(), ref.theta), auvplan::test::tol::kAccumulated);
  EXPECT_LT(auvplan::test::rel_error(pred.theta_covariance(), ref.a.inverse()),
            auvplan::test::tol::kAccumulated);
  for (int i = 0; i < 20; ++i) {
    const Vec3 x(rng.uniform(-2, 12), rng.uniform(-2, 12), rng.uniform(-4, 0));
    const SnrPrediction pr = pred.predict(x);
    EXPECT_NEAR(pr.mean_db, ref.mean(x), auvplan::test::tol::kAccumulated);
    EXPECT_NEAR(pred.predict_mean(x), pr.mean_db, auvplan::test::tol::kDoubleLoose);
    EXPECT_NEAR(pr.latent_variance_db2, ref.latent_variance(x), auvplan::test::tol::kAccumulated);
  }
  // A sum of log terms of order 10 over the survey, so kAccumulated scaled by the sum.
  constexpr double kLogLikelihoodTol = 1e-8;
  EXPECT_NEAR(pred.log_likelihood(HyperObjective::reml), ref.reml(), kLogLikelihoodTol);
  EXPECT_NEAR(pred.log_likelihood(HyperObjective::ml), ref.ml(), kLogLikelihoodTol);
}

TEST(SnrPredictor, UniversalKrigingVarianceExceedsSimpleKriging) {
  const Channel ch(ChannelParams{}, {kBuoy}, 6);
  Rng rng(3);
  const Data d = channel_data(ch, rng, 30);
  PredictorParams gls, fixed;
  fixed.trend = TrendMode::fixed;
  SnrPredictor a(gls, kBuoy, 30), b(fixed, kBuoy, 30);
  a.fit(d.pos, d.snr);
  b.fit(d.pos, d.snr);
  for (int i = 0; i < 30; ++i) {
    const Vec3 x(rng.uniform(-20, 30), rng.uniform(-20, 30), rng.uniform(-5, 0));
    // The GLS term u^T (H^T Omega^-1 H)^-1 u is a PSD quadratic form.
    EXPECT_GE(a.predict(x).latent_variance_db2, b.predict(x).latent_variance_db2 - 1e-12);
    // Simple kriging never exceeds the prior variance s^2.
    EXPECT_LE(b.predict(x).latent_variance_db2, 3.3419 * 3.3419 + 1e-12);
  }
}

TEST(SnrPredictor, InterpolatesMeasurementsWithoutMultipath) {
  const Channel ch(ChannelParams{}, {kBuoy}, 7);
  Rng rng(4);
  const Data d = channel_data(ch, rng, 25);
  PredictorParams p;
  p.hyper.sigma_mp_db = 0.0;
  SnrPredictor pred(p, kBuoy, 25);
  pred.fit(d.pos, d.snr);
  for (int i = 0; i < 25; ++i) {
    const SnrPrediction pr = pred.predict(d.pos[i]);
    // Without multipath the kriging system is nearly singular at the data.
    constexpr double kInterpolationTol = 1e-6;
    EXPECT_NEAR(pr.mean_db, d.snr[i], kInterpolationTol);
    EXPECT_LT(pr.latent_variance_db2, 1e-6);
  }
}

class Incremental : public ::testing::TestWithParam<TrendMode> {};

TEST_P(Incremental, AddMeasurementEqualsFromScratchFit) {
  const Channel ch(ChannelParams{}, {kBuoy}, 8);
  Rng rng(5);
  const Data d = channel_data(ch, rng, 60);
  PredictorParams p;
  p.trend = GetParam();
  SnrPredictor inc(p, kBuoy, 64), full(p, kBuoy, 64);
  inc.fit(std::span(d.pos).first(10), std::span(d.snr).first(10));
  for (int i = 10; i < 60; ++i)
    ASSERT_EQ(inc.add_measurement(d.pos[i], d.snr[i]), AddStatus::added);
  full.fit(d.pos, d.snr);
  EXPECT_EQ(inc.size(), 60);
  EXPECT_EQ(inc.diagnostics().refactorizations, 1);  // only the survey fit
  EXPECT_LT(auvplan::test::rel_error(inc.theta(), full.theta()), auvplan::test::tol::kAccumulated);
  for (int i = 0; i < 25; ++i) {
    const Vec3 x(rng.uniform(-2, 12), rng.uniform(-2, 12), rng.uniform(-4, 0));
    const SnrPrediction a = inc.predict(x), b = full.predict(x);
    EXPECT_NEAR(a.mean_db, b.mean_db, auvplan::test::tol::kAccumulated);
    EXPECT_NEAR(a.variance_db2, b.variance_db2, auvplan::test::tol::kAccumulated);
    EXPECT_NEAR(inc.predict_mean(x), full.predict_mean(x), auvplan::test::tol::kAccumulated);
  }
  // A sum of log terms of order 10 over the survey, so kAccumulated scaled by the sum.
  constexpr double kLogLikelihoodTol = 1e-8;
  EXPECT_NEAR(inc.log_likelihood(), full.log_likelihood(), kLogLikelihoodTol);
}

INSTANTIATE_TEST_SUITE_P(AllTrendModes, Incremental,
                         ::testing::Values(TrendMode::gls, TrendMode::ols, TrendMode::fixed),
                         [](const ::testing::TestParamInfo<TrendMode>& param_info) {
                           return to_string(param_info.param);
                         });

TEST(SnrPredictor, GrowsBeyondCapacityAndStaysConsistent) {
  const Channel ch(ChannelParams{}, {kBuoy}, 9);
  Rng rng(6);
  const Data d = channel_data(ch, rng, 30);
  const PredictorParams p;
  SnrPredictor inc(p, kBuoy, 5), full(p, kBuoy, 30);
  inc.fit(std::span(d.pos).first(5), std::span(d.snr).first(5));
  for (int i = 5; i < 30; ++i) inc.add_measurement(d.pos[i], d.snr[i]);
  full.fit(d.pos, d.snr);
  EXPECT_GE(inc.capacity(), 30);
  EXPECT_GE(inc.diagnostics().reallocations, 1);
  const Vec3 x(4, 4, -1);
  EXPECT_NEAR(inc.predict(x).mean_db, full.predict(x).mean_db, auvplan::test::tol::kAccumulated);
  EXPECT_NEAR(inc.predict(x).variance_db2, full.predict(x).variance_db2,
              auvplan::test::tol::kAccumulated);
}

TEST(SnrPredictor, DuplicatePositionsWithoutMultipathRaiseJitter) {
  const Channel ch(ChannelParams{}, {kBuoy}, 10);
  Rng rng(7);
  Data d = channel_data(ch, rng, 20);
  for (int i = 0; i < 5; ++i) {  // exact duplicates, as from a vehicle hovering in place
    d.pos.push_back(d.pos[static_cast<std::size_t>(i)]);
    d.snr.push_back(d.snr[static_cast<std::size_t>(i)] + 0.3);
  }
  PredictorParams p;
  p.hyper.sigma_mp_db = 0.0;
  SnrPredictor full(p, kBuoy, 32), inc(p, kBuoy, 32);
  full.fit(d.pos, d.snr);
  const SnrPredictorDiagnostics fd = full.diagnostics();
  EXPECT_GT(fd.jitter_raises, 0);
  EXPECT_GT(fd.jitter_rel, p.jitter_floor_rel);
  EXPECT_LE(fd.jitter_rel, p.jitter_max_rel);
  EXPECT_GE(fd.min_pivot * fd.min_pivot, p.pivot_tol_rel * 3.3419 * 3.3419);
  // The incremental path reaches the same rung of the jitter ladder, by refactorising once.
  inc.fit(std::span(d.pos).first(20), std::span(d.snr).first(20));
  EXPECT_DOUBLE_EQ(inc.diagnostics().jitter_rel, p.jitter_floor_rel);
  for (std::size_t i = 20; i < d.pos.size(); ++i) inc.add_measurement(d.pos[i], d.snr[i]);
  EXPECT_DOUBLE_EQ(inc.diagnostics().jitter, fd.jitter);
  EXPECT_EQ(inc.diagnostics().refactorizations, 2);
  for (int i = 0; i < 10; ++i) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    const SnrPrediction a = inc.predict(x), b = full.predict(x);
    ASSERT_TRUE(std::isfinite(a.mean_db) && std::isfinite(a.variance_db2));
    constexpr double kJitteredTol = 1e-6;  // both paths solve a jittered, ill-conditioned system
    EXPECT_NEAR(a.mean_db, b.mean_db, kJitteredTol);
    EXPECT_NEAR(a.variance_db2, b.variance_db2, kJitteredTol);
  }
  // At a duplicated point the prediction is the average of its two measurements.
  // The nugget pulls the duplicated point slightly towards its neighbours.
  constexpr double kDuplicateTol = 1e-3;
  EXPECT_NEAR(full.predict_mean(d.pos[0]), d.snr[0] + 0.15, kDuplicateTol);
}

TEST(SnrPredictor, FewerThanTwoDistinctRangesIsAClearError) {
  PredictorParams p;
  SnrPredictor pred(p, kBuoy, 8);
  // All on a sphere of radius 3 m around the buoy: h2 is the same for every row.
  const std::vector<Vec3> sphere = {kBuoy + Vec3(3, 0, 0), kBuoy + Vec3(0, 3, 0),
                                    kBuoy + Vec3(0, 0, -3), kBuoy + Vec3(0, -3, 0)};
  const std::vector<double> snr = {30, 31, 29, 30.5};
  try {
    pred.fit(sphere, snr);
    FAIL() << "expected auvplan::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 distinct ranges"), std::string::npos) << what;
    EXPECT_NE(what.find("got 4 measurement"), std::string::npos) << what;
  }
  EXPECT_FALSE(pred.is_fitted());
  EXPECT_THROW(pred.fit({}, {}), Error);
  p.trend = TrendMode::ols;
  SnrPredictor ols(p, kBuoy, 8);
  EXPECT_THROW(ols.fit(std::span(sphere).first(1), std::span(snr).first(1)), Error);
  // Fixed theta needs no ranges at all.
  p.trend = TrendMode::fixed;
  SnrPredictor fixed(p, kBuoy, 8);
  EXPECT_NO_THROW(fixed.fit(sphere, snr));
  EXPECT_TRUE(std::isfinite(fixed.predict_mean(Vec3(0, 0, -1))));
  EXPECT_FALSE(fixed.diagnostics().theta_identifiable);
}

TEST(SnrPredictor, RejectsNonFiniteAndMismatchedInput) {
  SnrPredictor pred(PredictorParams{}, kBuoy, 8);
  const std::vector<Vec3> pos = {Vec3(0, 0, -1), Vec3(1, 1, -1), Vec3(3, 0, -2)};
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_THROW(pred.fit(pos, two), ConfigError);
  const std::vector<double> bad = {1.0, std::nan(""), 3.0};
  EXPECT_THROW(pred.fit(pos, bad), Error);
  const std::vector<double> ok = {10.0, 12.0, 9.0};
  pred.fit(pos, ok);
  EXPECT_EQ(pred.add_measurement(Vec3(1, 2, std::nan("")), 3.0), AddStatus::rejected_non_finite);
  EXPECT_EQ(pred.add_measurement(Vec3(1, 2, -1), std::numeric_limits<double>::infinity()),
            AddStatus::rejected_non_finite);
  EXPECT_EQ(pred.size(), 3);
  PredictorParams badp;
  badp.hyper.correlation_length = 0.0;
  EXPECT_THROW(SnrPredictor(badp, kBuoy, 8), ConfigError);
  EXPECT_THROW(SnrPredictor(PredictorParams{}, kBuoy, 0), ConfigError);
}

TEST(SnrPredictor, SetHyperparametersEqualsFreshFit) {
  const Channel ch(ChannelParams{}, {kBuoy}, 11);
  Rng rng(8);
  const Data d = channel_data(ch, rng, 40);
  PredictorParams p;
  SnrPredictor a(p, kBuoy, 40);
  a.fit(d.pos, d.snr);
  const KrigingHyperparams h{2.5, 3.0, 0.5};
  a.set_hyperparameters(h);
  p.hyper = h;
  SnrPredictor b(p, kBuoy, 40);
  b.fit(d.pos, d.snr);
  EXPECT_LT(auvplan::test::rel_error(a.theta(), b.theta()), auvplan::test::tol::kDouble);
  EXPECT_NEAR(a.predict_mean(Vec3(3, 3, -1)), b.predict_mean(Vec3(3, 3, -1)),
              auvplan::test::tol::kDoubleLoose);
  EXPECT_THROW(a.set_hyperparameters({-1.0, 1.0, 1.0}), ConfigError);
}

// Held-out points from the true channel (random-Fourier-feature shadowing, multipath 1 dB),
// true hyperparameters: kriging must beat the path-loss trend clearly, and the predicted
// variance must be calibrated: P(|error| <= 1 sd) = 0.683 for a Gaussian.
TEST(SnrPredictor, KrigingBeatsPathLossAndIsCalibrated) {
  const ChannelParams cp;
  double se_krig = 0, se_trend = 0;
  long within = 0, total = 0;
  for (int seed = 0; seed < 12; ++seed) {
    const Channel ch(cp, {kBuoy}, 300 + seed);
    Rng rng(700 + seed);
    const Data d = channel_data(ch, rng, 200);
    SnrPredictor pred(PredictorParams{}, kBuoy, 200);
    pred.fit(d.pos, d.snr);
    for (int i = 0; i < 150; ++i) {
      const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
      const double latent = ch.mean_snr_db(x, 0);
      const double measured = ch.true_snr_db(x, 0, &rng);
      const SnrPrediction pr = pred.predict(x);
      se_krig += (pr.mean_db - latent) * (pr.mean_db - latent);
      se_trend += (pred.trend_db(x) - latent) * (pred.trend_db(x) - latent);
      within += std::abs(pr.mean_db - measured) <= std::sqrt(pr.variance_db2);
      ++total;
    }
  }
  const double rmse_krig = std::sqrt(se_krig / total), rmse_trend = std::sqrt(se_trend / total);
  EXPECT_LT(rmse_krig, 0.8 * rmse_trend)
      << "kriging " << rmse_krig << " dB, trend " << rmse_trend << " dB";
  const double frac = static_cast<double>(within) / total;
  EXPECT_GE(frac, 0.60);
  EXPECT_LE(frac, 0.76);
}

TEST(SnrPredictor, RemlFitOfSigmaAloneHasClosedForm) {
  // With m = 0 and L fixed, Omega = s^2 R (+ a 1e-10 relative jitter), GLS theta does not
  // depend on s, and REML is maximised at s^2 = r^T R^-1 r / (n - 2).
  Rng rng(9);
  const KrigingHyperparams truth{3.0, 2.0, 0.0};
  const std::vector<Vec3> pos = test::uniform_box(rng, 60, kLo, kHi);
  const Data d = test::gp_draw(rng, pos, kBuoy, Vec2(-50, 3.95), -100.0, truth);
  PredictorParams p;
  p.hyper = {1.0, 2.0, 0.0};
  SnrPredictor pred(p, kBuoy, 60);
  pred.fit(d.pos, d.snr);
  HyperFitOptions o;
  o.fit_correlation_length = false;
  o.fit_sigma_mp = false;
  o.x_tol_rel = 1e-10;
  o.multistarts = 1;
  const HyperFitResult r = pred.fit_hyperparameters(o);
  const KrigingHyperparams unit{1.0, 2.0, 0.0};
  const DenseKriging ref(d, kBuoy, unit, -100.0, 1e-10);
  const Eigen::VectorXd resid = ref.z - ref.hmat * ref.theta;
  const double s2_hat = resid.dot(ref.omega_inv * resid) / (60 - 2);
  EXPECT_NEAR(r.hyper.sigma_sh_db, std::sqrt(s2_hat), 1e-5 * std::sqrt(s2_hat));
  EXPECT_EQ(r.hyper.correlation_length, 2.0);
  EXPECT_EQ(r.hyper.sigma_mp_db, 0.0);
  EXPECT_TRUE(r.converged) << r.message;
}

TEST(SnrPredictor, HyperparameterFitImprovesLikelihoodAndInstallsResult) {
  Rng rng(10);
  const KrigingHyperparams truth{3.3419, 2.0, 1.0};
  const std::vector<Vec3> pos = test::uniform_box(rng, 120, kLo, kHi);
  const Data d = test::gp_draw(rng, pos, kBuoy, Vec2(-50, 3.95), -100.0, truth);
  PredictorParams p;
  p.hyper = truth;
  SnrPredictor at_truth(p, kBuoy, 120);
  at_truth.fit(d.pos, d.snr);
  p.hyper = {1.0, 0.5, 3.0};  // a poor start
  SnrPredictor pred(p, kBuoy, 120);
  pred.fit(d.pos, d.snr);
  HyperFitOptions o;
  o.multistarts = 2;
  const HyperFitResult r = pred.fit_hyperparameters(o);
  EXPECT_TRUE(std::isfinite(r.log_likelihood));
  EXPECT_GT(r.log_likelihood, r.initial_log_likelihood);
  EXPECT_GE(r.log_likelihood, at_truth.log_likelihood() - 1e-6);  // the MLE beats the truth
  EXPECT_NEAR(pred.log_likelihood(), r.log_likelihood, auvplan::test::tol::kAccumulated);
  EXPECT_EQ(pred.hyperparameters().sigma_sh_db, r.hyper.sigma_sh_db);
  EXPECT_EQ(pred.theta(), r.theta);
  EXPECT_EQ(r.starts, 2);
  EXPECT_GT(r.evaluations, 10);
  EXPECT_GE(r.hyper.correlation_length, o.correlation_length_min);
  EXPECT_LE(r.hyper.correlation_length, o.correlation_length_max);
  // Loose sanity on a 120-point sample (the tight recovery test is in the slow suite).
  EXPECT_NEAR(r.hyper.sigma_sh_db, truth.sigma_sh_db, 0.5 * truth.sigma_sh_db);
  o.max_evaluations = 5;
  EXPECT_THROW(pred.fit_hyperparameters(o), ConfigError);
}

}  // namespace
}  // namespace auvplan::channel
