#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "auvplan/channel/acoustics.hpp"
#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::channel {
namespace {

TEST(Thorp, MatchesHandArithmetic) {
  // f = 1 kHz:  0.11*1/2 + 44*1/4101 + 2.75e-4*1 + 0.003 = 0.055 + 0.0107291 + 0.000275 + 0.003
  EXPECT_NEAR(thorp_absorption_db_per_km(1.0), 0.055 + 44.0 / 4101.0 + 0.000275 + 0.003,
              test::tol::kRoundoff);
  EXPECT_NEAR(thorp_absorption_db_per_km(1.0), 0.0690041, test::tol::kQuoted7Decimals);
  // f = 10 kHz: 0.11*100/101 + 44*100/4200 + 0.0275 + 0.003 = 0.1089109 + 1.0476190 + 0.0305
  EXPECT_NEAR(thorp_absorption_db_per_km(10.0), 0.1089109 + 1.0476190 + 0.0305,
              test::tol::kQuoted7Decimals);
  EXPECT_NEAR(thorp_absorption_db_per_km(10.0), 1.1870299, test::tol::kQuoted7Decimals);
  // f = 25 kHz (default carrier): 0.11*625/626 + 44*625/4725 + 0.171875 + 0.003
  //   = 0.1098243 + 5.8201058 + 0.174875 = 6.1048051
  EXPECT_NEAR(thorp_absorption_db_per_km(25.0), 6.1048051, test::tol::kQuoted7Decimals);
  // f = 100 kHz: 0.11*1e4/10001 + 44*1e4/14100 + 2.75 + 0.003 = 0.1099890 + 31.2056738 + 2.753
  EXPECT_NEAR(thorp_absorption_db_per_km(100.0), 34.0686628, test::tol::kQuoted7Decimals);
}

TEST(Thorp, FiniteAndIncreasingOverTheAcceptedRange) {
  double prev = 0.0;
  for (double f = kMinFrequencyKhz; f <= kMaxFrequencyKhz; f *= 1.05) {
    const double a = thorp_absorption_db_per_km(f);
    ASSERT_TRUE(std::isfinite(a));
    EXPECT_GT(a, prev) << "f = " << f;
    prev = a;
  }
  // The edges: 0.1 kHz is the 0.003 dB/km floor plus 0.0012; 1 MHz is ~319 dB/km.
  EXPECT_NEAR(thorp_absorption_db_per_km(0.1), 0.0041992, test::tol::kQuoted7Decimals);
  EXPECT_NEAR(thorp_absorption_db_per_km(1000.0), 318.93334, test::tol::kQuoted5Decimals);
}

TEST(Absorption, IsAlphaTimesRangeInKm) {
  // 20 m at 25 kHz: 0.02 km * 6.1048051 dB/km = 0.1220961 dB (the "~0.1 dB" of the defaults).
  EXPECT_NEAR(absorption_loss_db(20.0, 25.0), 0.1220961, test::tol::kQuoted7Decimals);
  EXPECT_DOUBLE_EQ(absorption_loss_db(0.0, 25.0), 0.0);
  EXPECT_NEAR(absorption_loss_db(2000.0, 10.0), 2.0 * 1.1870299, test::tol::kQuoted6Decimals);
}

TEST(Spreading, TenKLog10D) {
  EXPECT_NEAR(spreading_loss_db(10.0, 3.95), 39.5, test::tol::kDouble);
  EXPECT_NEAR(spreading_loss_db(100.0, 1.5), 30.0, test::tol::kDouble);
  EXPECT_NEAR(spreading_loss_db(1.0, 2.0), 0.0, test::tol::kRoundoff);
}

TEST(AmbientNoise, MatchesHandArithmeticAt10kHz) {
  // s = 0.5, w = 0, f = 10 kHz, log10 f = 1:
  //   turbulence 17 - 30 = -13
  //   shipping   40 + 0 + 26 - 60 log10(10.03) = 66 - 60 * 1.00130093 = 5.921944
  //   wind       50 + 0 + 20 - 40 log10(10.4)  = 70 - 40 * 1.01703334 = 29.318666
  //   thermal    -15 + 20 = 5
  //   total      10 log10(10^-1.3 + 10^0.5921944 + 10^2.9318666 + 10^0.5)
  //            = 10 log10(0.0501187 + 3.9093 + 854.95 + 3.16228) = 29.354704
  const AmbientNoise n = ambient_noise(10.0, 0.5, 0.0);
  EXPECT_NEAR(n.turbulence_db, -13.0, test::tol::kDouble);
  EXPECT_NEAR(n.shipping_db, 5.921944, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(n.wind_db, 29.318666, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(n.thermal_db, 5.0, test::tol::kDouble);
  EXPECT_NEAR(n.total_db, 29.354704, test::tol::kQuoted6Decimals);
}

TEST(AmbientNoise, MatchesHandArithmeticAt1And100kHz) {
  // f = 1 kHz, s = 1, w = 4 m/s, log10 f = 0:
  //   turbulence 17; shipping 40 + 10 - 60 log10(1.03) = 50 - 0.770233 = 49.229767;
  //   wind 50 + 15 - 40 log10(1.4) = 65 - 5.845121 = 59.154879; thermal -15;
  //   total 10 log10(50.12 + 83753 + 823306 + 0.0316) = 59.575907
  const AmbientNoise a = ambient_noise(1.0, 1.0, 4.0);
  EXPECT_NEAR(a.turbulence_db, 17.0, test::tol::kDouble);
  EXPECT_NEAR(a.shipping_db, 49.229767, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(a.wind_db, 59.154879, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(a.thermal_db, -15.0, test::tol::kDouble);
  EXPECT_NEAR(a.total_db, 59.575907, test::tol::kQuoted6Decimals);
  // f = 100 kHz, s = 0, w = 0: thermal (-15 + 40 = 25) dominates wind (9.930651):
  //   total 10 log10(10^-4.3 + 10^-3.8008 + 10^0.9930651 + 10^2.5) = 25.133103
  const AmbientNoise b = ambient_noise(100.0, 0.0, 0.0);
  EXPECT_NEAR(b.thermal_db, 25.0, test::tol::kDouble);
  EXPECT_NEAR(b.wind_db, 9.930651, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(b.total_db, 25.133103, test::tol::kQuoted6Decimals);
}

TEST(AmbientNoise, TotalIsAtLeastEachComponentAndAtMostMaxPlus6dB) {
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const double f = std::exp(rng.uniform(std::log(kMinFrequencyKhz), std::log(kMaxFrequencyKhz)));
    const AmbientNoise n = ambient_noise(f, rng.uniform(), rng.uniform(0.0, 30.0));
    const double mx = std::max({n.turbulence_db, n.shipping_db, n.wind_db, n.thermal_db});
    EXPECT_GE(n.total_db, mx - 1e-12);
    EXPECT_LE(n.total_db, mx + 10.0 * std::log10(4.0) + 1e-12);  // four equal terms at most
  }
}

TEST(NoiseLevel, ConstantOrAmbientTimesBandwidth) {
  AcousticParams p;
  EXPECT_DOUBLE_EQ(noise_level_db(p), -100.0);
  p.noise_mode = NoiseMode::ambient;
  p.frequency_khz = 10.0;
  p.shipping_activity = 0.5;
  p.wind_speed = 0.0;
  p.noise_bandwidth_hz = 1.0;
  EXPECT_NEAR(noise_level_db(p), 29.354704, test::tol::kQuoted6Decimals);
  p.noise_bandwidth_hz = 5000.0;  // + 10 log10(5000) = + 36.989700
  EXPECT_NEAR(noise_level_db(p), 29.354704 + 36.989700, test::tol::kQuoted6Decimals);
}

TEST(PathLoss, PaperDefaultsGiveFiftyMinus39point5Log10D) {
  const AcousticParams p;
  // d = 1 m: 50 - 0 - 0.001 * 6.1048051
  EXPECT_NEAR(path_loss_snr_db(p, 1.0), 50.0 - 0.0061048, test::tol::kQuoted7Decimals);
  // d = 10 m: 50 - 39.5 - 0.0610481 = 10.4389519
  EXPECT_NEAR(path_loss_snr_db(p, 10.0), 10.4389519, test::tol::kQuoted7Decimals);
  // Start (0,0,-3) to buoy 1 (5,2,0): d = sqrt(38) = 6.164414, 50 - 39.5 log10 d = 18.799274,
  // minus absorption 0.0376326.
  EXPECT_NEAR(path_loss_snr_db(p, std::sqrt(38.0)), 18.799274 - 0.0376326,
              test::tol::kQuoted6Decimals);
  // The default epsilon is -100 dB and within 0.13 dB of N0 + A(d) for d <= 20 m.
  EXPECT_DOUBLE_EQ(nominal_epsilon_db(p, 0.0), -100.0);
  EXPECT_NEAR(nominal_epsilon_db(p, 20.0), -100.0 + 0.1220961, test::tol::kQuoted7Decimals);
}

TEST(PathLoss, FallsStrictlyWithRange) {
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    AcousticParams p;
    p.spreading_exponent = rng.uniform(0.5, 4.0);
    p.frequency_khz = std::exp(rng.uniform(std::log(kMinFrequencyKhz), std::log(kMaxFrequencyKhz)));
    p.noise_mode = trial % 2 == 0 ? NoiseMode::constant : NoiseMode::ambient;
    double prev = path_loss_snr_db(p, p.min_range);
    for (double d = p.min_range * 1.01; d < 1e4; d *= 1.01) {
      const double s = path_loss_snr_db(p, d);
      ASSERT_LT(s, prev) << "d = " << d << ", k = " << p.spreading_exponent
                         << ", f = " << p.frequency_khz;
      prev = s;
    }
  }
}

TEST(PathLoss, ZeroRangeIsClampedToMinRange) {
  const AcousticParams p;  // min_range = 0.1 m
  const double at_min = path_loss_snr_db(p, 0.1);
  // 50 + 39.5 (log10 0.1 = -1) - 0.0001 * 6.1048
  EXPECT_NEAR(at_min, 89.5 - 0.00061048, test::tol::kQuoted7Decimals);
  EXPECT_DOUBLE_EQ(path_loss_snr_db(p, 0.0), at_min);
  EXPECT_DOUBLE_EQ(path_loss_snr_db(p, 0.05), at_min);
  EXPECT_DOUBLE_EQ(clamped_range(0.0, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(clamped_range(3.0, 0.1), 3.0);
  EXPECT_TRUE(std::isnan(clamped_range(std::nan(""), 0.1)));  // NaN is not hidden
}

}  // namespace
}  // namespace auvplan::channel
