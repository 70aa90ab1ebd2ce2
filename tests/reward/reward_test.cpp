#include "auvplan/reward/reward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::reward {
namespace {

RewardInputs random_inputs(Rng& rng) {
  RewardInputs in;
  for (int i = 0; i < 8; ++i) in.state_error(i) = rng.uniform(-10, 10);
  in.parallax_h_sum = rng.uniform(0, 2);
  in.parallax_v_sum = rng.uniform(0, 2);
  in.sonar_range =
      rng.uniform() < 0.2 ? std::numeric_limits<double>::infinity() : rng.uniform(0, 10);
  in.snr_max_db = rng.uniform(-10, 60);
  in.nearest_buoy_distance = rng.uniform(0, 15);
  in.collided = rng.uniform() < 0.1;
  in.left_bounds = rng.uniform() < 0.1;
  in.reached_target = rng.uniform() < 0.1;
  return in;
}

TEST(Reward, GoldenValueOfEquation20) {
  RewardParams p;
  p.k1 = 0.6, p.k2 = 0.01, p.k3 = 26, p.snr_threshold_db = 25;
  RewardInputs in;
  in.state_error << 3, 4, 0, 0, 0, 0, 0, 0;  // ||e|| = 5
  in.parallax_h_sum = 0.2;
  in.parallax_v_sum = 0.1;
  in.snr_max_db = 20.0;  // below threshold: r_snr = 1 / 10^2
  const RewardBreakdown b = compute_reward(p, in);
  EXPECT_DOUBLE_EQ(b.track, -0.6 * 5);
  EXPECT_DOUBLE_EQ(b.avoid, -0.01 * 0.3);
  EXPECT_DOUBLE_EQ(b.comm, -26 * 0.01);
  EXPECT_DOUBLE_EQ(b.terminal, 0.0);
  EXPECT_DOUBLE_EQ(b.total, -3.0 - 0.003 - 0.26);
}

TEST(Reward, SnrTermIsZeroAtAndAboveThreshold) {
  RewardParams p;
  RewardInputs in;
  in.snr_max_db = p.snr_threshold_db;
  EXPECT_EQ(comm_term(p, in), 0.0);
  in.snr_max_db = p.snr_threshold_db - 1e-9;
  EXPECT_NEAR(comm_term(p, in), -std::pow(10.0, -p.snr_threshold_db / 10), test::tol::kDouble);
  // The paper's sign form of (19): (0.5 sign(SNR - th) - 0.5) / 10^(SNR/10).
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    in.snr_max_db = rng.uniform(-20, 60);
    const double d = in.snr_max_db - p.snr_threshold_db;
    const double sign = d > 0 ? 1.0 : (d < 0 ? -1.0 : 0.0);
    if (d == 0) continue;  // sign(0) = 0 would give -0.5/...: the paper's case split says 0
    const double paper = (0.5 * sign - 0.5) / std::pow(10.0, in.snr_max_db / 10);
    EXPECT_NEAR(comm_term(p, in), paper, 1e-12 * std::abs(paper));
  }
}

TEST(Reward, TrackingModes) {
  RewardParams p;
  Vec8 e;
  e << 1, 2, 2, 0.5, 1, 0, 0, 0;
  p.tracking = TrackingMode::position;
  EXPECT_DOUBLE_EQ(tracking_term(p, e), -3.0);
  p.tracking = TrackingMode::state;
  EXPECT_DOUBLE_EQ(tracking_term(p, e), -std::sqrt(9 + 0.25 + 1));
}

TEST(Reward, AvoidanceVariants) {
  RewardParams p;
  RewardInputs in;
  in.parallax_h_sum = 0.3;
  in.parallax_v_sum = 0.2;
  in.sonar_range = 2.0;
  p.avoidance = AvoidanceMode::parallax_hv;
  EXPECT_DOUBLE_EQ(avoidance_term(p, in), -0.5);
  p.avoidance = AvoidanceMode::parallax_h;
  EXPECT_DOUBLE_EQ(avoidance_term(p, in), -0.3);
  p.avoidance = AvoidanceMode::sonar;
  EXPECT_DOUBLE_EQ(avoidance_term(p, in), -p.sonar_scale / 2.0);
  in.sonar_range = std::numeric_limits<double>::infinity();
  EXPECT_EQ(avoidance_term(p, in), 0.0);
  in.sonar_range = 0.0;
  EXPECT_TRUE(std::isfinite(avoidance_term(p, in)));
  p.avoidance = AvoidanceMode::off;
  EXPECT_EQ(avoidance_term(p, in), 0.0);
}

TEST(Reward, DegreesScaleTheAvoidanceTermAndNothingElse) {
  RewardParams rad, deg;
  deg.angle_unit = AngleUnit::degrees;
  RewardInputs in;
  in.state_error(0) = 2.0;
  in.parallax_h_sum = 0.25;  // 14.32394... degrees
  in.parallax_v_sum = 0.5;   // 28.64788... degrees
  in.snr_max_db = 10.0;
  EXPECT_NEAR(avoidance_term(deg, in), -42.971834634811, 1e-9);
  const RewardBreakdown a = compute_reward(rad, in), b = compute_reward(deg, in);
  EXPECT_EQ(a.track, b.track);
  EXPECT_EQ(a.comm, b.comm);
  EXPECT_NEAR(b.avoid, a.avoid * 180.0 / 3.14159265358979323846, 1e-12);
  // The sonar term stands in for a parallax, so it takes the same unit.
  rad.avoidance = deg.avoidance = AvoidanceMode::sonar;
  in.sonar_range = 2.0;
  EXPECT_NEAR(avoidance_term(deg, in), -rad.sonar_scale / 2.0 * 57.29577951308232, 1e-12);
  AngleUnit u = AngleUnit::radians;
  EXPECT_TRUE(parse_angle_unit("degrees", u));
  EXPECT_EQ(u, AngleUnit::degrees);
  EXPECT_FALSE(parse_angle_unit("deg", u));
  EXPECT_EQ(to_string(AngleUnit::radians), "radians");
}

TEST(Reward, DiskModel) {
  RewardParams p;
  p.comm = CommMode::disk;
  RewardInputs in;
  in.nearest_buoy_distance = p.disk_range;
  EXPECT_EQ(comm_term(p, in), 0.0);
  in.nearest_buoy_distance = p.disk_range + 0.01;
  EXPECT_LT(comm_term(p, in), 0.0);
  p.comm = CommMode::off;
  EXPECT_EQ(comm_term(p, in), 0.0);
}

TEST(Reward, ThresholdReferenceMeasuresTheShortfall) {
  RewardParams absolute, shortfall;
  shortfall.snr_reference = SnrReference::threshold;
  RewardInputs in;
  // 5 dB short of the 25 dB modem: the link misses by a factor 10^0.5 = 3.16227766...
  in.snr_max_db = 20.0;
  EXPECT_NEAR(comm_term(absolute, in), -0.01, 1e-15);
  EXPECT_NEAR(comm_term(shortfall, in), -3.1622776601683795, 1e-12);
  // Just below the threshold a lost link costs 1 for every modem, whatever its SNR_th.
  for (const double th : {5.0, 25.0, 40.0}) {
    shortfall.snr_threshold_db = th;
    in.snr_max_db = th - 1e-9;
    EXPECT_NEAR(comm_term(shortfall, in), -1.0, 1e-9);
    in.snr_max_db = th;
    EXPECT_EQ(comm_term(shortfall, in), 0.0);
  }
  // The reading is the printed term times 10^(SNR_th/10), at every SNR below the threshold.
  shortfall.snr_threshold_db = absolute.snr_threshold_db;
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    in.snr_max_db = rng.uniform(-20, 25);
    const double printed = comm_term(absolute, in);
    EXPECT_NEAR(comm_term(shortfall, in), printed * std::pow(10.0, 2.5),
                1e-12 * std::abs(printed) * 316.3);
  }
  // The disk model's lost link costs what the SNR term costs just below the threshold.
  shortfall.comm = CommMode::disk;
  in.nearest_buoy_distance = shortfall.disk_range + 0.01;
  EXPECT_DOUBLE_EQ(comm_term(shortfall, in), -1.0);
  in.nearest_buoy_distance = shortfall.disk_range;
  EXPECT_EQ(comm_term(shortfall, in), 0.0);
  SnrReference r = SnrReference::absolute;
  EXPECT_TRUE(parse_snr_reference("threshold", r));
  EXPECT_EQ(r, SnrReference::threshold);
  EXPECT_FALSE(parse_snr_reference("relative", r));
  EXPECT_EQ(to_string(SnrReference::absolute), "absolute");
}

TEST(Reward, PropertiesOverRandomInputs) {
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    RewardParams p;
    p.k1 = rng.uniform(0, 2), p.k2 = rng.uniform(0, 1), p.k3 = rng.uniform(0, 30);
    const RewardInputs in = random_inputs(rng);
    const RewardBreakdown b = compute_reward(p, in);
    // The breakdown sums to the total.
    EXPECT_DOUBLE_EQ(b.total, b.track + b.avoid + b.comm + b.terminal);
    // Bounds: tracking and avoidance never reward; the SNR term lies in [-K3 10^(-SNR/10), 0].
    EXPECT_LE(b.track, 0.0);
    EXPECT_LE(b.avoid, 0.0);
    EXPECT_LE(b.comm, 0.0);
    EXPECT_GE(b.comm, -p.k3 * std::pow(10.0, -in.snr_max_db / 10) - 1e-12);
    EXPECT_GE(b.track, -p.k1 * in.state_error.norm() - 1e-12);
    // A zero weight disables its term.
    RewardParams z = p;
    z.k1 = z.k2 = z.k3 = 0;
    const RewardBreakdown bz = compute_reward(z, in);
    EXPECT_EQ(bz.track, 0.0);
    EXPECT_EQ(bz.avoid, 0.0);
    EXPECT_EQ(bz.comm, 0.0);
  }
}

TEST(Reward, TerminalTerm) {
  RewardParams p;
  p.goal_bonus = 7;
  RewardInputs in;
  in.collided = true;
  EXPECT_DOUBLE_EQ(terminal_term(p, in), -p.collision_penalty);
  in.collided = false;
  in.left_bounds = true;
  EXPECT_DOUBLE_EQ(terminal_term(p, in), -p.bounds_penalty);
  in.left_bounds = false;
  in.reached_target = true;
  EXPECT_DOUBLE_EQ(terminal_term(p, in), 7.0);
}

TEST(Reward, ValidateAndEnumStrings) {
  RewardParams p;
  EXPECT_TRUE(validate(p).empty());
  p.k2 = -1;
  p.disk_range = 0;
  const Issues issues = validate(p);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].path, "reward.k2");
  EXPECT_EQ(issues[1].path, "reward.disk_range");
  AvoidanceMode a;
  EXPECT_TRUE(parse_avoidance_mode("sonar", a));
  EXPECT_EQ(a, AvoidanceMode::sonar);
  EXPECT_FALSE(parse_avoidance_mode("radar", a));
  CommMode c;
  EXPECT_TRUE(parse_comm_mode(to_string(CommMode::disk), c));
  EXPECT_EQ(c, CommMode::disk);
  TrackingMode t;
  EXPECT_TRUE(parse_tracking_mode("position", t));
  EXPECT_EQ(t, TrackingMode::position);
}

}  // namespace
}  // namespace auvplan::reward
