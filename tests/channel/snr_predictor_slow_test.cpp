// Long-running statistical checks of the SNR predictor (label: slow, ~30 s).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/snr_predictor.hpp"
#include "channel/synthetic.hpp"

namespace auvplan::channel {
namespace {

const Vec3 kBuoy(5, 5, 0);

// Survey-then-path design of an episode in the paper's 10 x 10 x 3 m region: n/2 uniform
// survey points, then n/2 samples 0.25 m apart along a smooth random walk (reflected at the
// walls). The close pairs along the path are what makes the multipath variance identifiable.
std::vector<Vec3> survey_and_path(Rng& rng, int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n / 2; ++i)
    p.emplace_back(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
  Vec3 c(rng.uniform(0, 10), rng.uniform(0, 10), -1.5), v(1, 0, 0);
  const Vec3 lo(0, 0, -3), hi(10, 10, 0);
  while (static_cast<int>(p.size()) < n) {
    v += 0.3 * Vec3(rng.normal(), rng.normal(), 0.3 * rng.normal());
    v.normalize();
    c += 0.25 * v;
    for (int k = 0; k < 3; ++k) {
      if (c(k) < lo(k)) {
        c(k) = 2 * lo(k) - c(k);
        v(k) = -v(k);
      }
      if (c(k) > hi(k)) {
        c(k) = 2 * hi(k) - c(k);
        v(k) = -v(k);
      }
    }
    p.push_back(c);
  }
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Tolerances, from 12 seeds x 350 samples of exact GP data (s = 3.3419 dB, L = 2 m, m = 1 dB):
//   every seed: s within 25%;
//   >= 9 of 12 seeds: L within 40% and m within 40% (the exponential kernel trades s, L and m
//   off against each other, single-seed L errors of ~60% occur at this n);
//   medians over seeds: s, L and m within 20%.
TEST(SnrPredictorSlow, RemlRecoversHyperparametersFrom350Samples) {
  const KrigingHyperparams truth{3.3419, 2.0, 1.0};
  std::vector<double> s, len, mp;
  int len_ok = 0, mp_ok = 0;
  const int seeds = 12;
  for (int seed = 0; seed < seeds; ++seed) {
    Rng rng(1000 + seed);
    const std::vector<Vec3> pos = survey_and_path(rng, 350);
    const test::Data d = test::gp_draw(rng, pos, kBuoy, Vec2(-50, 3.95), -100.0, truth);
    PredictorParams p;
    p.hyper = {2.0, 1.0, 2.0};  // deliberately off
    SnrPredictor pred(p, kBuoy, 350);
    pred.fit(d.pos, d.snr);
    const HyperFitResult r = pred.fit_hyperparameters();
    ASSERT_TRUE(std::isfinite(r.log_likelihood));
    EXPECT_TRUE(r.converged) << "seed " << seed << ": " << r.message;
    EXPECT_NEAR(r.hyper.sigma_sh_db, truth.sigma_sh_db, 0.25 * truth.sigma_sh_db)
        << "seed " << seed;
    len_ok += std::abs(r.hyper.correlation_length / truth.correlation_length - 1.0) <= 0.4;
    mp_ok += std::abs(r.hyper.sigma_mp_db / truth.sigma_mp_db - 1.0) <= 0.4;
    s.push_back(r.hyper.sigma_sh_db);
    len.push_back(r.hyper.correlation_length);
    mp.push_back(r.hyper.sigma_mp_db);
  }
  EXPECT_GE(len_ok, 9);
  EXPECT_GE(mp_ok, 9);
  EXPECT_NEAR(median(s), truth.sigma_sh_db, 0.2 * truth.sigma_sh_db);
  EXPECT_NEAR(median(len), truth.correlation_length, 0.2 * truth.correlation_length);
  EXPECT_NEAR(median(mp), truth.sigma_mp_db, 0.2 * truth.sigma_mp_db);
}

// The full pipeline on the simulated channel (random-Fourier-feature shadowing, which is only
// approximately the GP the predictor assumes): fitted hyperparameters still give kriging a
// clear edge over the path-loss trend and calibrated variances.
TEST(SnrPredictorSlow, FittedPredictorOnTrueChannelIsAccurateAndCalibrated) {
  const ChannelParams cp;
  double se_krig = 0, se_trend = 0;
  long within = 0, total = 0;
  for (int seed = 0; seed < 10; ++seed) {
    const Channel ch(cp, {kBuoy}, 50 + seed);
    Rng rng(90 + seed);
    const std::vector<Vec3> pos = survey_and_path(rng, 300);
    std::vector<double> snr;
    for (const Vec3& x : pos) snr.push_back(ch.true_snr_db(x, 0, &rng));
    SnrPredictor pred(PredictorParams{}, kBuoy, 300);
    pred.fit(pos, snr);
    HyperFitOptions o;
    o.multistarts = 2;
    pred.fit_hyperparameters(o);
    for (int i = 0; i < 200; ++i) {
      const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
      const double latent = ch.mean_snr_db(x, 0), measured = ch.true_snr_db(x, 0, &rng);
      const SnrPrediction pr = pred.predict(x);
      se_krig += (pr.mean_db - latent) * (pr.mean_db - latent);
      se_trend += (pred.trend_db(x) - latent) * (pred.trend_db(x) - latent);
      within += std::abs(pr.mean_db - measured) <= std::sqrt(pr.variance_db2);
      ++total;
    }
  }
  const double rmse_krig = std::sqrt(se_krig / total), rmse_trend = std::sqrt(se_trend / total);
  EXPECT_LT(rmse_krig, 0.8 * rmse_trend) << rmse_krig << " vs " << rmse_trend;
  const double frac = static_cast<double>(within) / total;
  EXPECT_GE(frac, 0.60);
  EXPECT_LE(frac, 0.76);
}

}  // namespace
}  // namespace auvplan::channel
