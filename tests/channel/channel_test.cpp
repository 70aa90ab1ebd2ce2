#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/channel/acoustics.hpp"
#include "auvplan/channel/channel.hpp"
#include "support/paper.hpp"
#include "support/tolerance.hpp"

namespace auvplan::channel {
namespace {

// Section IV-A: start (0, 0, -3), buoys (5, 2, 0), (4, 7.5, 0), (10, 9.5, 0), target (10, 9.5, -1).
using test::kPaperBuoys;
const Vec3 kStart(0, 0, -3);
const Vec3 kTarget(10, 9.5, -1);

ChannelParams no_fading() {
  ChannelParams p;
  p.shadowing.sigma_db = 0.0;
  p.multipath_sigma_db = 0.0;
  return p;
}

TEST(Channel, PaperScenarioWithoutFadingMatchesHandValues) {
  const Channel ch(no_fading(), kPaperBuoys, 0);
  // Distances from the start: sqrt(38) = 6.164414, sqrt(81.25) = 9.013878, sqrt(199.25)
  // = 14.115594; 50 - 39.5 log10 d = 18.799274, 12.280988, 4.586883; absorption 6.1048051e-3 dB/m *
  // d.
  const double a = 6.1048051e-3;
  EXPECT_NEAR(ch.mean_snr_db(kStart, 0), 18.799274 - a * 6.164414, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(ch.mean_snr_db(kStart, 1), 12.280988 - a * 9.013878, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(ch.mean_snr_db(kStart, 2), 4.586883 - a * 14.115594, test::tol::kQuoted6Decimals);
  const SnrMax start = ch.max_mean_snr(kStart);
  EXPECT_EQ(start.buoy, 0);
  // SNR_th = 25 dB: disconnected at the start (Fig. 9(f), k = 1), connected at the target
  // (1 m under buoy 3: 50 dB minus 0.006 dB of absorption).
  EXPECT_LT(start.snr_db, 25.0);  // SNR_th (reward.snr_threshold_db)
  const SnrMax target = ch.max_mean_snr(kTarget);
  EXPECT_EQ(target.buoy, 2);
  EXPECT_NEAR(target.snr_db, 50.0 - a * 1.0, test::tol::kAccumulated);
  EXPECT_GT(target.snr_db, 25.0);
  // 25 dB is reached at 10^(25 / 39.5) = 4.2945 m (minus ~0.026 dB of absorption there).
  constexpr double kRadiusRounding = 1e-5;  // the radius is quoted to 6 decimals, times a
  EXPECT_NEAR(ch.mean_snr_db(Vec3(10, 9.5, -4.294488), 2), 25.0 - a * 4.294488, kRadiusRounding);
}

TEST(Channel, FallsMonotonicallyWithRangeWithoutShadowing) {
  const Channel ch(no_fading(), kPaperBuoys, 0);
  Rng rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    Vec3 dir(rng.normal(), rng.normal(), -std::abs(rng.normal()));
    dir.normalize();
    double prev = ch.mean_snr_db(kPaperBuoys[1] + 0.1 * dir, 1);
    for (double r = 0.11; r < 200.0; r *= 1.02) {
      const double s = ch.mean_snr_db(kPaperBuoys[1] + r * dir, 1);
      ASSERT_LT(s, prev);
      prev = s;
    }
  }
}

TEST(Channel, ZeroRangeIsClamped) {
  const Channel ch(no_fading(), kPaperBuoys, 0);
  EXPECT_DOUBLE_EQ(ch.range(kPaperBuoys[0], 0), 0.1);
  const double at_buoy = ch.mean_snr_db(kPaperBuoys[0], 0);
  EXPECT_TRUE(std::isfinite(at_buoy));
  EXPECT_NEAR(at_buoy, 89.5 - 6.1048051e-4, test::tol::kQuoted7Decimals);
  EXPECT_DOUBLE_EQ(ch.mean_snr_db(kPaperBuoys[0] + Vec3(0, 0, -0.05), 0), at_buoy);
}

TEST(Channel, TrueSnrAddsShadowingAndZeroMeanMultipath) {
  ChannelParams p;
  p.multipath_sigma_db = 1.5;
  const Channel ch(p, kPaperBuoys, 3);
  const Vec3 x(2, 3, -1.5);
  EXPECT_DOUBLE_EQ(ch.mean_snr_db(x, 1), ch.path_loss_snr_db(x, 1) + ch.shadowing_db(x, 1));
  EXPECT_DOUBLE_EQ(ch.true_snr_db(x, 1, nullptr), ch.mean_snr_db(x, 1));
  EXPECT_NE(ch.shadowing_db(x, 1), 0.0);
  Rng rng(12);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double e = ch.true_snr_db(x, 1, &rng) - ch.mean_snr_db(x, 1);
    sum += e;
    sum2 += e * e;
  }
  constexpr double kMomentTol = 0.05;     // about 4 standard errors of the multipath mean and std
  EXPECT_NEAR(sum / n, 0.0, kMomentTol);  // se 1.5 / sqrt(2e4) = 0.011
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.5, kMomentTol);
  // Seeded: the same multipath stream gives the same measurement.
  Rng r1(99), r2(99);
  EXPECT_EQ(ch.true_snr_db(x, 0, &r1), ch.true_snr_db(x, 0, &r2));
}

TEST(Channel, DeterministicForSeedAndDifferentAcrossSeeds) {
  const ChannelParams p;
  const Channel a(p, kPaperBuoys, 10), b(p, kPaperBuoys, 10), c(p, kPaperBuoys, 11);
  const Vec3 x(3, 4, -2);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(a.mean_snr_db(x, j), b.mean_snr_db(x, j));
    EXPECT_NE(a.mean_snr_db(x, j), c.mean_snr_db(x, j));
  }
}

TEST(Channel, AmbientNoiseModeUsesTheNoiseModel) {
  ChannelParams p = no_fading();
  p.acoustic.noise_mode = NoiseMode::ambient;
  p.acoustic.frequency_khz = 10.0;
  p.acoustic.source_level_db = 170.0;  // dB re uPa at 1 m
  p.acoustic.spreading_exponent = 1.5;
  const Channel ch(p, {Vec3(0, 0, 0)}, 0);
  EXPECT_NEAR(ch.noise_db(), 29.354704, test::tol::kQuoted6Decimals);
  // d = 100 m: 170 - 30 - 0.11870299 - 29.354704
  EXPECT_NEAR(ch.mean_snr_db(Vec3(0, 0, -100), 0), 170.0 - 30.0 - 0.11870299 - 29.354704,
              test::tol::kQuoted6Decimals);
}

}  // namespace
}  // namespace auvplan::channel
