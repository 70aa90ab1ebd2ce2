#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/shadowing_field.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::channel {
namespace {

Vec3 random_unit(Rng& rng) {
  Vec3 v(rng.normal(), rng.normal(), rng.normal());
  return v / v.norm();
}

TEST(ShadowingField, DeterministicForASeedAndRepeatable) {
  const ShadowingParams p;
  const ShadowingField a(p, 42), b(p, 42), c(p, 43);
  Rng rng(1);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const Vec3 x(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-5, 0));
    const double va = a.value(x);
    EXPECT_EQ(va, a.value(x));  // same point twice: bit-identical
    EXPECT_EQ(va, b.value(x));  // same seed: bit-identical
    differ += va != c.value(x);
  }
  EXPECT_EQ(differ, 100);
  EXPECT_EQ(a.num_features(), 256);
}

TEST(ShadowingField, ZeroSigmaOrDefaultIsTheZeroField) {
  ShadowingParams p;
  p.sigma_db = 0.0;
  const ShadowingField z(p, 5);
  const ShadowingField d;
  EXPECT_EQ(z.value(Vec3(1, 2, 3)), 0.0);
  EXPECT_EQ(d.value(Vec3(1, 2, 3)), 0.0);
}

TEST(ShadowingField, InvalidParamsThrow) {
  ShadowingParams p;
  p.correlation_length = -1.0;
  EXPECT_THROW(ShadowingField(p, 0), ConfigError);
}

// Ensemble covariance over seeds against sigma^2 exp(-r / L). With S = 600 seeds x 8 pairs
// per lag the standard error of the normalised estimate is <= sqrt((1 + rho^2) / 4800) < 0.021,
// so 0.07 is > 3 standard errors.
TEST(ShadowingField, EnsembleCovarianceIsExponential) {
  ShadowingParams p;
  p.sigma_db = 3.3419;
  p.correlation_length = 2.0;
  const double s2 = p.sigma_db * p.sigma_db;
  const double lags[] = {0.0, 0.5, 1.0, 2.0, 4.0};  // in units of L
  double sum[5] = {}, sum_mean = 0.0;
  int count = 0;
  Rng rng(2024);
  const int seeds = 600, pairs = 8;
  for (int s = 0; s < seeds; ++s) {
    const ShadowingField f(p, 1000 + s);
    for (int k = 0; k < pairs; ++k) {
      // Pairs far apart (50 m >> L) so they are nearly independent within one realisation.
      const Vec3 x = Vec3(50.0 * k, 0, -1) + Vec3(rng.uniform(), rng.uniform(), rng.uniform());
      const Vec3 dir = random_unit(rng);
      const double fx = f.value(x);
      sum_mean += fx;
      ++count;
      for (int l = 0; l < 5; ++l) sum[l] += fx * f.value(x + lags[l] * p.correlation_length * dir);
    }
  }
  constexpr double kMeanTol = 0.05;  // about 4 standard errors of the mean over 4800 draws
  EXPECT_NEAR(sum_mean / count / p.sigma_db, 0.0, kMeanTol);
  for (int l = 0; l < 5; ++l) {
    const double rho = sum[l] / count / s2;
    // About 4 standard errors of a correlation over 4800 pairs.
    constexpr double kCorrelationTol = 0.07;
    EXPECT_NEAR(rho, std::exp(-lags[l]), kCorrelationTol) << "lag " << lags[l] << " L";
  }
}

TEST(ShadowingField, MarginalIsGaussianWithStdSigma) {
  ShadowingParams p;
  p.sigma_db = 2.0;
  Rng rng(9);
  double m1 = 0, m2 = 0, m4 = 0;
  const int n = 4000;
  for (int s = 0; s < n; ++s) {
    const ShadowingField f(p, 77 + s);
    const double v =
        f.value(Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 0))) / p.sigma_db;
    m1 += v;
    m2 += v * v;
    m4 += v * v * v * v;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  constexpr double kMeanTol = 0.06;  // about 4 standard errors (the se of each moment is beside it)
  EXPECT_NEAR(m1, 0.0, kMeanTol);    // se 1/sqrt(4000) = 0.016
  constexpr double kVarianceTol = 0.08;            // about 4 standard errors
  EXPECT_NEAR(m2, 1.0, kVarianceTol);              // se sqrt(2/4000) = 0.022
  constexpr double kKurtosisTol = 0.4;             // about 5 standard errors
  EXPECT_NEAR(m4 / (m2 * m2), 3.0, kKurtosisTol);  // Gaussian kurtosis; se ~ sqrt(24/4000) = 0.08
}

TEST(ShadowingField, ChannelBuoysGetIndependentFields) {
  ChannelParams cp;
  const std::vector<Vec3> buoys = {Vec3(0, 0, 0), Vec3(5, 0, 0)};
  double cross = 0.0, auto0 = 0.0, auto1 = 0.0;
  Rng rng(4);
  const int seeds = 1500;
  for (int s = 0; s < seeds; ++s) {
    const Channel ch(cp, buoys, s);
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), -1.0);
    const double a = ch.shadowing_db(x, 0), b = ch.shadowing_db(x, 1);
    cross += a * b;
    auto0 += a * a;
    auto1 += b * b;
  }
  // Same point, different buoys: correlation ~ 0 (se ~ 1/sqrt(1500) = 0.026).
  constexpr double kCorrelationTol = 0.1;  // about 4 standard errors
  EXPECT_NEAR(cross / std::sqrt(auto0 * auto1), 0.0, kCorrelationTol);
  // Buoy j's field depends only on (seed, j): adding a third buoy leaves the first two alone.
  const Channel two(cp, buoys, 7);
  const Channel three(cp, {buoys[0], buoys[1], Vec3(9, 9, 0)}, 7);
  EXPECT_EQ(two.shadowing_db(Vec3(1, 2, -1), 1), three.shadowing_db(Vec3(1, 2, -1), 1));
}

}  // namespace
}  // namespace auvplan::channel
