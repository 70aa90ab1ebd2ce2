#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/channel_params.hpp"
#include "auvplan/channel/predictor_params.hpp"
#include "auvplan/channel/snr_map.hpp"

namespace auvplan::channel {
namespace {

bool has_path(const Issues& issues, const std::string& path) {
  for (const Issue& i : issues)
    if (i.path == path) return true;
  return false;
}

TEST(ChannelParams, DefaultsAreValid) {
  EXPECT_TRUE(validate(ChannelParams{}).empty()) << format_issues(validate(ChannelParams{}));
  EXPECT_TRUE(validate(PredictorParams{}).empty()) << format_issues(validate(PredictorParams{}));
  EXPECT_TRUE(validate(HyperFitOptions{}).empty()) << format_issues(validate(HyperFitOptions{}));
  EXPECT_TRUE(validate(GridSpec{}).empty());
}

TEST(ChannelParams, FrequencyOutOfRangeNamesPathRangeAndValue) {
  ChannelParams p;
  p.acoustic.frequency_khz = 5000.0;
  const Issues issues = validate(p);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(format_issues(issues),
            "channel.acoustic.frequency_khz: must be in [0.1, 1000] kHz, got 5000");
  p.acoustic.frequency_khz = 0.05;
  EXPECT_TRUE(has_path(validate(p), "channel.acoustic.frequency_khz"));
  p.acoustic.frequency_khz = kMinFrequencyKhz;  // edges are accepted
  EXPECT_TRUE(validate(p).empty());
  p.acoustic.frequency_khz = kMaxFrequencyKhz;
  EXPECT_TRUE(validate(p).empty());
}

TEST(ChannelParams, CollectsEveryProblem) {
  ChannelParams p;
  p.acoustic.frequency_khz = std::numeric_limits<double>::quiet_NaN();
  p.acoustic.source_level_db = std::numeric_limits<double>::infinity();
  p.acoustic.shipping_activity = 1.5;
  p.acoustic.wind_speed = -1.0;
  p.acoustic.noise_bandwidth_hz = 0.0;
  p.acoustic.min_range = 0.0;
  p.shadowing.sigma_db = -3.0;
  p.shadowing.correlation_length = 0.0;
  p.shadowing.num_features = 4;
  p.multipath_sigma_db = -1.0;
  const Issues issues = validate(p);
  EXPECT_EQ(issues.size(), 10u) << format_issues(issues);
  for (const char* path : {"channel.acoustic.frequency_khz", "channel.acoustic.source_level_db",
                           "channel.acoustic.shipping_activity", "channel.acoustic.wind_speed",
                           "channel.acoustic.noise_bandwidth_hz", "channel.acoustic.min_range",
                           "channel.shadowing.sigma_db", "channel.shadowing.correlation_length",
                           "channel.shadowing.num_features", "channel.multipath_sigma_db"})
    EXPECT_TRUE(has_path(issues, path)) << path;
}

TEST(ChannelParams, NegativeVarianceMessage) {
  ChannelParams p;
  p.shadowing.sigma_db = -3.0;
  EXPECT_EQ(format_issues(validate(p)),
            "channel.shadowing.sigma_db: must be in [0, 50] dB, got -3");
}

TEST(ChannelParams, EnumStringsRoundTrip) {
  for (NoiseMode m : {NoiseMode::constant, NoiseMode::ambient}) {
    NoiseMode out = m == NoiseMode::constant ? NoiseMode::ambient : NoiseMode::constant;
    ASSERT_TRUE(parse_noise_mode(to_string(m), out));
    EXPECT_EQ(out, m);
  }
  NoiseMode keep = NoiseMode::ambient;
  EXPECT_FALSE(parse_noise_mode("Constant", keep));
  EXPECT_EQ(keep, NoiseMode::ambient);
  for (TrendMode m : {TrendMode::gls, TrendMode::ols, TrendMode::fixed}) {
    TrendMode out = TrendMode::gls;
    ASSERT_TRUE(parse_trend_mode(to_string(m), out));
    EXPECT_EQ(out, m);
  }
  TrendMode t = TrendMode::ols;
  EXPECT_FALSE(parse_trend_mode("wls", t));
  HyperObjective o = HyperObjective::ml;
  ASSERT_TRUE(parse_hyper_objective("reml", o));
  EXPECT_EQ(o, HyperObjective::reml);
  EXPECT_EQ(to_string(HyperObjective::ml), "ml");
}

TEST(PredictorParams, CatchesBadHyperparametersAndJitterPolicy) {
  PredictorParams p;
  p.hyper.sigma_sh_db = 0.0;
  p.hyper.correlation_length = -1.0;
  p.hyper.sigma_mp_db = std::numeric_limits<double>::quiet_NaN();
  p.epsilon_db = std::numeric_limits<double>::infinity();
  p.theta_fixed(1) = std::numeric_limits<double>::quiet_NaN();
  p.min_range = 0.0;
  p.jitter_floor_rel = 1e-6;
  p.jitter_max_rel = 1e-8;  // below the floor and below 100 x pivot_tol_rel: two issues
  const Issues issues = validate(p);
  EXPECT_EQ(issues.size(), 8u) << format_issues(issues);
  for (const char* path :
       {"channel.predictor.hyper.sigma_sh_db", "channel.predictor.hyper.correlation_length",
        "channel.predictor.hyper.sigma_mp_db", "channel.predictor.epsilon_db",
        "channel.predictor.theta_fixed[1]", "channel.predictor.min_range",
        "channel.predictor.jitter_max_rel"})
    EXPECT_TRUE(has_path(issues, path)) << path;
  PredictorParams short_ladder;  // could give up before any jitter the pivots clear
  short_ladder.pivot_tol_rel = 1e-4;
  short_ladder.jitter_max_rel = 5e-3;
  const Issues ladder = validate(short_ladder, "channel.predictor");
  ASSERT_EQ(ladder.size(), 1u) << format_issues(ladder);
  EXPECT_TRUE(has_path(ladder, "channel.predictor.jitter_max_rel"));
  EXPECT_NE(format_issues(ladder).find("must be at least 100 x pivot_tol_rel = 0.01"),
            std::string::npos)
      << format_issues(ladder);
  short_ladder.jitter_max_rel = 1e-2;
  EXPECT_TRUE(validate(short_ladder, "channel.predictor").empty());
  KrigingHyperparams zero_mp;
  zero_mp.sigma_mp_db = 0.0;  // no multipath is allowed
  EXPECT_TRUE(validate(zero_mp).empty());
}

TEST(HyperFitOptions, BoundsMustBeOrdered) {
  HyperFitOptions o;
  o.correlation_length_min = 5.0;
  o.correlation_length_max = 1.0;
  o.sigma_mp_min_db = 0.0;
  o.multistarts = 0;
  const Issues issues = validate(o);
  EXPECT_EQ(issues.size(), 3u) << format_issues(issues);
  EXPECT_TRUE(has_path(issues, "channel.hyper_fit.correlation_length_min"));
  EXPECT_TRUE(has_path(issues, "channel.hyper_fit.sigma_mp_min_db"));
  EXPECT_TRUE(has_path(issues, "channel.hyper_fit.multistarts"));
}

TEST(Channel, ConstructorThrowsConfigErrorWithPaths) {
  ChannelParams p;
  p.acoustic.frequency_khz = 5000.0;
  try {
    const Channel ch(p, {Vec3(0, 0, 0)}, 1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("channel.acoustic.frequency_khz"), std::string::npos)
        << e.what();
  }
  try {
    const Channel ch(ChannelParams{}, {Vec3(0, 0, 0), Vec3(1, std::nan(""), 0)}, 1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("channel.buoys[1][1]"), std::string::npos) << e.what();
  }
}

TEST(GridSpec, RejectsEmptyOrHugeGrids) {
  GridSpec g;
  g.x_max = -1.0;
  g.resolution = 0.0;
  const Issues issues = validate(g);
  EXPECT_TRUE(has_path(issues, "snr_map.x_max"));
  EXPECT_TRUE(has_path(issues, "snr_map.resolution"));
  GridSpec huge;
  huge.resolution = 1e-4;  // 1e10 cells
  EXPECT_TRUE(has_path(validate(huge), "snr_map.resolution"));
}

}  // namespace
}  // namespace auvplan::channel
