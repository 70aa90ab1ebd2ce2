#include "auvplan/eval/metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "auvplan/core/error.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/eval/metrics_json.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/tolerance.hpp"

namespace auvplan::eval {
namespace {

using env::EpisodeEnd;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTh = 10.0;  // SNR threshold of the hand-made episodes, dB

/// The EpisodeLog header for one buoy (B1) and two obstacles (C1, C2), plus one
/// extra column, which the metrics must ignore.
std::vector<std::string> log_header() {
  // clang-format off
  return {"k", "t", "x", "y", "z", "psi", "u", "v", "w", "r",
          "tau_cmd_u", "tau_cmd_v", "tau_cmd_w", "tau_cmd_r", "tau_u", "tau_v", "tau_w", "tau_r",
          "F1", "F2", "F3", "F4", "F5", "F6", "sat1", "sat2", "sat3", "sat4", "sat5", "sat6",
          "min_clearance", "collision", "out_of_bounds",
          "snr_true_B1", "snr_pred_B1", "snr_max",
          "theta_h_C1", "theta_h_C2", "theta_v_C1", "theta_v_C2", "clearance_C1", "clearance_C2",
          "sonar_range", "reward_track", "reward_avoid", "reward_comm", "reward_terminal", "reward",
          "end", "policy_out0"};
  // clang-format on
}

/// An episode of `steps` steps (steps + 1 rows) at rest: k = row, t = 0.1 k,
/// every other entry 0 (end = running) except clearances, which are out of range (inf).
Table episode(int steps) {
  Table t;
  t.header = log_header();
  for (int i = 0; i <= steps; ++i) {
    std::vector<double> row(t.header.size(), 0.0);
    row[static_cast<std::size_t>(t.column("k"))] = i;
    row[static_cast<std::size_t>(t.column("t"))] = 0.1 * i;
    for (const char* c : {"min_clearance", "clearance_C1", "clearance_C2"})
      row[static_cast<std::size_t>(t.column(c))] = kInf;
    t.rows.push_back(std::move(row));
  }
  return t;
}

/// Overwrites column `name` with `values` (one per row).
void set_column(Table& t, const std::string& name, const std::vector<double>& values) {
  const int c = t.column(name);
  ASSERT_GE(c, 0) << name;
  ASSERT_EQ(values.size(), t.rows.size()) << name;
  for (std::size_t i = 0; i < values.size(); ++i)
    t.rows[i][static_cast<std::size_t>(c)] = values[i];
}

void set_end(Table& t, EpisodeEnd e) {
  t.rows.back()[static_cast<std::size_t>(t.column("end"))] = static_cast<double>(e);
}

/// Metrics of an episode whose end is `e`, with an otherwise quiet table.
EpisodeMetrics ended(EpisodeEnd e, int steps = 3) {
  Table t = episode(steps);
  set_end(t, e);
  return compute_metrics(t, kTh);
}

std::string error_of(const Table& t) {
  try {
    compute_metrics(t, kTh);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

// ---- path, time, effort ----------------------------------------------------

// 20 step rows after row 0, with hand-chosen terms: track -1 .. -20, avoid 0.5 and -0.25 once
// each, comm -0.1 everywhere but one NaN, terminal -1000 once.
Table reward_terms_log() {
  Table t;
  t.header = {"reward_track", "reward_avoid", "reward_comm", "reward_terminal"};
  t.rows.push_back({0.0, 0.0, 0.0, 0.0});
  for (int k = 1; k <= 20; ++k)
    t.rows.push_back({-static_cast<double>(k),
                      k == 3   ? 0.5
                      : k == 7 ? -0.25
                               : 0.0,
                      k == 9 ? std::numeric_limits<double>::quiet_NaN() : -0.1,
                      k == 20 ? -1000.0 : 0.0});
  return t;
}

TEST(RewardMagnitudes, MeanPercentileMaxAndNonzeroShareOfEachTermByHand) {
  const Table log = reward_terms_log();
  const RewardMagnitudes m = reward_magnitudes({&log});
  EXPECT_EQ(m.steps, 20);
  // |track| = 1..20: mean 10.5; nearest-rank p95 = the ceil(19)-th = 19.
  EXPECT_DOUBLE_EQ(m.track.mean_abs, 10.5);
  EXPECT_DOUBLE_EQ(m.track.p95_abs, 19.0);
  EXPECT_DOUBLE_EQ(m.track.max_abs, 20.0);
  EXPECT_DOUBLE_EQ(m.track.nonzero_fraction, 1.0);
  // |avoid|: 18 zeros, 0.25, 0.5: mean 0.75 / 20, the 19th is 0.25.
  EXPECT_DOUBLE_EQ(m.avoid.mean_abs, 0.75 / 20.0);
  EXPECT_DOUBLE_EQ(m.avoid.p95_abs, 0.25);
  EXPECT_DOUBLE_EQ(m.avoid.max_abs, 0.5);
  EXPECT_DOUBLE_EQ(m.avoid.nonzero_fraction, 0.1);
  // comm: the NaN is left out, 19 values of 0.1 (p95: the ceil(18.05)-th = 19th).
  EXPECT_DOUBLE_EQ(m.comm.mean_abs, 0.1);
  EXPECT_DOUBLE_EQ(m.comm.p95_abs, 0.1);
  EXPECT_DOUBLE_EQ(m.comm.nonzero_fraction, 1.0);
  // terminal: one 1000 among 20: mean 50, but the 19th value is still 0.
  EXPECT_DOUBLE_EQ(m.terminal.mean_abs, 50.0);
  EXPECT_DOUBLE_EQ(m.terminal.p95_abs, 0.0);
  EXPECT_DOUBLE_EQ(m.terminal.max_abs, 1000.0);
  EXPECT_DOUBLE_EQ(m.terminal.nonzero_fraction, 0.05);
  // Two logs pool their steps.
  const RewardMagnitudes twice = reward_magnitudes({&log, &log});
  EXPECT_EQ(twice.steps, 40);
  EXPECT_DOUBLE_EQ(twice.track.mean_abs, 10.5);
  EXPECT_THAT(format_reward_magnitudes(m), ::testing::HasSubstr("over 20 steps"));
}

TEST(RewardMagnitudes, RefusesLogsWithoutTheTermsOrWithoutSteps) {
  Table no_comm = reward_terms_log();
  no_comm.header[2] = "other";
  EXPECT_THROW(reward_magnitudes({&no_comm}), ConfigError);
  Table only_reset = reward_terms_log();
  only_reset.rows.resize(1);
  EXPECT_THROW(reward_magnitudes({&only_reset}), ConfigError);
}

TEST(Metrics, StraightLineOf3_4_0StepsHasLength5PerStep) {
  Table t = episode(4);
  set_column(t, "x", {1, 4, 7, 10, 13});
  set_column(t, "y", {-2, 2, 6, 10, 14});
  set_column(t, "z", {-5, -5, -5, -5, -5});
  const EpisodeMetrics m = compute_metrics(t, kTh, Vec3(13.0, 14.0, -5.0 + 2.0));
  EXPECT_EQ(m.steps, 4);
  EXPECT_DOUBLE_EQ(m.path_length_m, 20.0);
  EXPECT_NEAR(m.duration_s, 0.4, test::tol::kDouble);
  EXPECT_DOUBLE_EQ(m.final_distance_m, 2.0);
}

TEST(Metrics, PathFollowsEveryTurnAndFinalDistanceIsNaNWithoutTarget) {
  // Out 3 m along x, back 3 m, then 2 m down: 8 m travelled, 2 m displaced.
  Table t = episode(3);
  set_column(t, "x", {0, 3, 0, 0});
  set_column(t, "z", {0, 0, 0, -2});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.path_length_m, 8.0);
  EXPECT_TRUE(std::isnan(m.final_distance_m));
}

TEST(Metrics, ConstantWrenchEnergyIsStepsTimesSumOfSquaresAndSkipsRow0) {
  const int n = 5;
  Table t = episode(n);
  const auto constant = [&](double v) {
    std::vector<double> c(n + 1, v);
    c[0] = 99.0;  // row 0 carries no action; a value here must not count
    return c;
  };
  set_column(t, "tau_u", constant(1.0));
  set_column(t, "tau_v", constant(-2.0));
  set_column(t, "tau_w", constant(3.0));
  set_column(t, "tau_r", constant(0.5));
  set_column(t, "tau_cmd_u", constant(2.0));
  set_column(t, "tau_cmd_r", constant(-1.0));
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.energy, n * (1.0 + 4.0 + 9.0 + 0.25));
  EXPECT_DOUBLE_EQ(m.energy_commanded, n * (4.0 + 1.0));
}

TEST(Metrics, ReturnSumsRewardOverStepRowsOnly) {
  Table t = episode(3);
  set_column(t, "reward", {100.0, 1.5, -0.5, 2.0});
  EXPECT_DOUBLE_EQ(compute_metrics(t, kTh).episode_return, 3.0);
}

// ---- clearance -------------------------------------------------------------

TEST(Metrics, ClearanceIsTheMinimumOverRowsWithInfMeaningOutOfRange) {
  Table t = episode(4);
  set_column(t, "min_clearance", {kInf, 3.0, 1.5, kInf, 2.5});
  set_column(t, "clearance_C1", {kInf, 3.0, 1.5, kInf, kInf});
  set_column(t, "clearance_C2", {kInf, kInf, kInf, kInf, 2.5});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 1.5);
  ASSERT_EQ(m.clearance.size(), 2u);
  EXPECT_EQ(m.clearance[0].name, "C1");
  EXPECT_DOUBLE_EQ(m.clearance[0].min_clearance, 1.5);
  EXPECT_EQ(m.clearance[1].name, "C2");
  EXPECT_DOUBLE_EQ(m.clearance[1].min_clearance, 2.5);
}

TEST(Metrics, ClearanceStaysInfWhenNothingIsEverInRangeAndCountsRow0) {
  Table t = episode(2);
  EXPECT_EQ(compute_metrics(t, kTh).min_clearance_m, kInf);
  // Row 0 is a real state: the vehicle may start close to an obstacle.
  set_column(t, "min_clearance", {0.7, kInf, kNaN});
  set_column(t, "clearance_C2", {0.7, kInf, kInf});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 0.7);
  EXPECT_EQ(m.clearance[0].min_clearance, kInf);
  EXPECT_DOUBLE_EQ(m.clearance[1].min_clearance, 0.7);
}

// ---- SNR -------------------------------------------------------------------

TEST(Metrics, SnrFractionAndSettleStepOfAnAlternatingLink) {
  Table t = episode(4);
  set_column(t, "snr_max", {kTh - 1, kTh + 1, kTh - 1, kTh + 1, kTh + 1});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.snr_fraction_above, 0.75);
  EXPECT_EQ(m.snr_settle_step, 3);
  EXPECT_DOUBLE_EQ(m.snr_mean_db, kTh + 0.5);
  EXPECT_DOUBLE_EQ(m.snr_final_db, kTh + 1);
  EXPECT_DOUBLE_EQ(m.snr_threshold_db, kTh);
}

TEST(Metrics, SnrAlwaysAboveSettlesAtTheFirstStepRow) {
  Table t = episode(3);
  set_column(t, "snr_max", {kTh + 5, kTh, kTh + 2, kTh + 3});  // exactly kTh counts as above
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_DOUBLE_EQ(m.snr_fraction_above, 1.0);
  EXPECT_EQ(m.snr_settle_step, 1);
}

TEST(Metrics, SnrBelowAtTheLastRowNeverSettles) {
  Table t = episode(3);
  set_column(t, "snr_max", {kTh + 1, kTh + 1, kTh + 1, kTh - 0.01});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_EQ(m.snr_settle_step, -1);
  EXPECT_NEAR(m.snr_fraction_above, 2.0 / 3.0, test::tol::kRoundoff);
}

TEST(Metrics, SnrSettleStepIsTheRowsKValueAndNaNCountsAsBelow) {
  // A log cut from a longer episode: k starts at 100.
  Table t = episode(4);
  set_column(t, "k", {100, 101, 102, 103, 104});
  set_column(t, "snr_max", {kTh + 1, kTh + 1, kNaN, kTh + 1, kTh + 1});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_EQ(m.snr_settle_step, 103);
  EXPECT_DOUBLE_EQ(m.snr_fraction_above, 0.75);
  EXPECT_TRUE(std::isnan(m.snr_mean_db));
}

TEST(Metrics, AnEpisodeWithoutStepsHasNaNSnrStatisticsAndZeroTotals) {
  Table t = episode(0);
  set_column(t, "snr_max", {kTh + 1});
  set_column(t, "reward", {5.0});
  set_column(t, "tau_u", {3.0});
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_EQ(m.steps, 0);
  EXPECT_EQ(m.duration_s, 0.0);
  EXPECT_EQ(m.path_length_m, 0.0);
  EXPECT_EQ(m.energy, 0.0);
  EXPECT_EQ(m.episode_return, 0.0);
  EXPECT_TRUE(std::isnan(m.snr_fraction_above));
  EXPECT_TRUE(std::isnan(m.snr_mean_db));
  EXPECT_EQ(m.snr_settle_step, -1);
  EXPECT_DOUBLE_EQ(m.snr_final_db, kTh + 1);
  EXPECT_EQ(m.end, EpisodeEnd::running);
}

// ---- outcome ---------------------------------------------------------------

TEST(Metrics, EndCodeSetsSuccessAndCollision) {
  struct Case {
    EpisodeEnd end;
    bool success, collision;
  };
  for (const Case& c :
       {Case{EpisodeEnd::running, false, false}, Case{EpisodeEnd::reached_target, true, false},
        Case{EpisodeEnd::collision, false, true}, Case{EpisodeEnd::out_of_bounds, false, false},
        Case{EpisodeEnd::step_limit, false, false}, Case{EpisodeEnd::non_finite, false, false}}) {
    const EpisodeMetrics m = ended(c.end);
    EXPECT_EQ(m.end, c.end) << env::to_string(c.end);
    EXPECT_EQ(m.success, c.success) << env::to_string(c.end);
    EXPECT_EQ(m.collision, c.collision) << env::to_string(c.end);
  }
}

TEST(Metrics, ContactDuringAnEpisodeThatGoesOnCountsAsCollision) {
  // A through-contact rollout: touched at step 2, then reached the target.
  Table t = episode(4);
  set_column(t, "collision", {0, 0, 1, 0, 0});
  set_end(t, EpisodeEnd::reached_target);
  const EpisodeMetrics m = compute_metrics(t, kTh);
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(m.collision);
}

// ---- bad input ---------------------------------------------------------------

TEST(Metrics, MissingColumnIsNamed) {
  for (const char* name : {"snr_max", "tau_u", "tau_cmd_r", "end", "reward", "min_clearance"}) {
    Table t = episode(2);
    const auto c = static_cast<std::size_t>(t.column(name));
    t.header.erase(t.header.begin() + static_cast<std::ptrdiff_t>(c));
    for (auto& row : t.rows) row.erase(row.begin() + static_cast<std::ptrdiff_t>(c));
    EXPECT_EQ(error_of(t), std::string("episode table: no column '") + name + "'");
  }
}

TEST(Metrics, EmptyRaggedOrBadEndTablesAreRejected) {
  Table empty = episode(2);
  empty.rows.clear();
  EXPECT_THAT(error_of(empty), HasSubstr("episode table: no rows"));

  Table ragged = episode(2);
  ragged.rows[1].pop_back();
  EXPECT_THAT(error_of(ragged), HasSubstr("row 1 has 49 values, the header has 50"));

  Table bad_end = episode(2);
  set_column(bad_end, "end", {0, 0, 7});
  EXPECT_THAT(error_of(bad_end),
              HasSubstr("row 2 column 'end': expected an EpisodeEnd code 0..5, got 7"));
  set_column(bad_end, "end", {0, 0, 1.5});
  EXPECT_THAT(error_of(bad_end), HasSubstr("got 1.5"));

  EXPECT_THROW(compute_metrics(episode(2), kNaN), ConfigError);
}

// ---- property ----------------------------------------------------------------

TEST(Metrics, PathIsNeverShorterThanTheDisplacementAndSettleIsConsistent) {
  std::mt19937 rng(20240611);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_int_distribution<int> length(0, 40);
  std::uniform_real_distribution<double> snr(kTh - 3.0, kTh + 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = length(rng);
    Table t = episode(n);
    std::vector<double> x(n + 1), y(n + 1), z(n + 1), s(n + 1);
    x[0] = step(rng), y[0] = step(rng), z[0] = step(rng), s[0] = snr(rng);
    for (int i = 1; i <= n; ++i) {
      x[i] = x[i - 1] + step(rng), y[i] = y[i - 1] + step(rng), z[i] = z[i - 1] + step(rng);
      s[i] = snr(rng);
    }
    set_column(t, "x", x);
    set_column(t, "y", y);
    set_column(t, "z", z);
    set_column(t, "snr_max", s);
    const EpisodeMetrics m = compute_metrics(t, kTh);
    const double displacement = Vec3(x[n] - x[0], y[n] - y[0], z[n] - z[0]).norm();
    EXPECT_GE(m.path_length_m, displacement * (1.0 - 1e-12)) << "trial " << trial;
    // Settle step: every row from it on is above, the row before it is not (or it is row 1).
    if (m.snr_settle_step >= 0) {
      for (int i = m.snr_settle_step; i <= n; ++i) {
        EXPECT_GE(s[i], kTh) << "trial " << trial;
      }
      if (m.snr_settle_step > 1) {
        EXPECT_LT(s[m.snr_settle_step - 1], kTh) << "trial " << trial;
      }
    } else if (n > 0) {
      EXPECT_LT(s[n], kTh) << "trial " << trial;
    }
    if (n > 0) {
      EXPECT_GE(m.snr_fraction_above, 0.0);
      EXPECT_LE(m.snr_fraction_above, 1.0);
    }
  }
}

// ---- the real log ------------------------------------------------------------

TEST(Metrics, ReadsTheTableOfARealRollout) {
  env::AuvEnv e(env::VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{},
                env::EnvParams{});
  const std::vector<Vec4> actions(12, Vec4(30.0, 0.0, 10.0, 2.0));
  const env::RolloutResult r = env::rollout(e, 3, actions, {});
  const EpisodeMetrics m = compute_metrics(r.log, kTh);
  EXPECT_EQ(m.steps, r.steps);
  EXPECT_EQ(m.end, r.end);
  EXPECT_EQ(m.clearance.size(), world::paper_scenario().obstacles.size());
  // Commanded energy is the sum of the applied actions' squares.
  EXPECT_NEAR(m.energy_commanded, r.steps * (900.0 + 100.0 + 4.0), test::tol::kAccumulated);
  EXPECT_GT(m.energy, 0.0);
  EXPECT_GT(m.path_length_m, 0.0);
  EXPECT_TRUE(std::isfinite(m.episode_return));
}

// ---- aggregate ---------------------------------------------------------------

/// Four episodes with known values: two successes, a collision, a timeout.
std::vector<EpisodeMetrics> batch() {
  std::vector<EpisodeMetrics> b(4);
  const EpisodeEnd ends[] = {EpisodeEnd::reached_target, EpisodeEnd::reached_target,
                             EpisodeEnd::collision, EpisodeEnd::step_limit};
  for (int i = 0; i < 4; ++i) {
    EpisodeMetrics& m = b[static_cast<std::size_t>(i)];
    m.end = ends[i];
    m.success = m.end == EpisodeEnd::reached_target;
    m.collision = m.end == EpisodeEnd::collision;
    m.steps = 10 * (i + 1);                       // 10 20 30 40
    m.path_length_m = 2.0 * (i + 1);              // 2 4 6 8
    m.energy = 100.0 * (i + 1);                   // 100 200 300 400
    m.min_clearance_m = i == 3 ? kInf : 1.0 + i;  // 1 2 3 inf
    m.snr_fraction_above = 0.25 * i;              // 0 .25 .5 .75
    m.episode_return = i % 2 == 0 ? 1.0 : -1.0;   // 1 -1 1 -1
    m.duration_s = 0.1 * m.steps;
    m.final_distance_m = kNaN;
  }
  return b;
}

TEST(Metrics, ClearanceOfCleanAndOfSuccessfulEpisodesLeavesCrashesOut) {
  std::vector<EpisodeMetrics> b = batch();
  b[2].min_clearance_m = -0.1;  // the collided episode went into the obstacle
  b[1].min_clearance_m = 0.4;
  const AggregateMetrics a = aggregate(b);
  EXPECT_DOUBLE_EQ(a.min_clearance_m.min, -0.1);  // a crash would pass for the closest pass
  // Without contact: episodes 0, 1 (and 3, which saw nothing): clearances 1 and 0.4.
  EXPECT_EQ(a.clean_min_clearance_m.count, 2);
  EXPECT_DOUBLE_EQ(a.clean_min_clearance_m.min, 0.4);
  EXPECT_DOUBLE_EQ(a.clean_min_clearance_m.mean, 0.7);
  // The closest pass: the smallest clearance of a successful episode.
  EXPECT_EQ(a.success_min_clearance_m.count, 2);
  EXPECT_DOUBLE_EQ(a.success_min_clearance_m.min, 0.4);
  b[0].collision = true;  // contact without ending the episode: no longer clean
  EXPECT_DOUBLE_EQ(aggregate(b).clean_min_clearance_m.min, 0.4);
  EXPECT_EQ(aggregate(b).clean_min_clearance_m.count, 1);
}

TEST(Metrics, SettleStepAveragesOnlyTheEpisodesThatSettle) {
  std::vector<EpisodeMetrics> b = batch();
  const int settle[] = {5, -1, 15, -1};  // episodes 1 and 3 end below the threshold
  for (std::size_t i = 0; i < b.size(); ++i) b[i].snr_settle_step = settle[i];
  const AggregateMetrics a = aggregate(b);
  EXPECT_EQ(a.snr_settle_step.count, 2);
  EXPECT_DOUBLE_EQ(a.snr_settle_step.mean, 10.0);
  EXPECT_DOUBLE_EQ(a.snr_settle_step.min, 5.0);
  EXPECT_DOUBLE_EQ(a.snr_settle_step.max, 15.0);
}

TEST(Metrics, AggregateRatesAndPopulationStd) {
  const AggregateMetrics a = aggregate(batch());
  EXPECT_EQ(a.episodes, 4);
  EXPECT_DOUBLE_EQ(a.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(a.collision_rate, 0.25);
  EXPECT_DOUBLE_EQ(a.timeout_rate, 0.25);
  EXPECT_DOUBLE_EQ(a.out_of_bounds_rate, 0.0);
  EXPECT_DOUBLE_EQ(a.non_finite_rate, 0.0);
  // 10 20 30 40: mean 25, population variance (225 + 25 + 25 + 225) / 4 = 125.
  EXPECT_DOUBLE_EQ(a.steps.mean, 25.0);
  EXPECT_DOUBLE_EQ(a.steps.std, std::sqrt(125.0));
  EXPECT_DOUBLE_EQ(a.steps.min, 10.0);
  EXPECT_DOUBLE_EQ(a.steps.max, 40.0);
  EXPECT_EQ(a.steps.count, 4);
  EXPECT_DOUBLE_EQ(a.energy.mean, 250.0);
  EXPECT_DOUBLE_EQ(a.episode_return.mean, 0.0);
  EXPECT_DOUBLE_EQ(a.episode_return.std, 1.0);
  EXPECT_DOUBLE_EQ(a.snr_fraction_above.mean, 0.375);
  // Only finite clearances: 1 2 3.
  EXPECT_EQ(a.min_clearance_m.count, 3);
  EXPECT_DOUBLE_EQ(a.min_clearance_m.mean, 2.0);
  EXPECT_DOUBLE_EQ(a.min_clearance_m.std, std::sqrt(2.0 / 3.0));
  EXPECT_DOUBLE_EQ(a.min_clearance_m.max, 3.0);
  EXPECT_EQ(a.final_distance_m.count, 0);
  EXPECT_TRUE(std::isnan(a.final_distance_m.mean));
  // Successes: episodes 0 and 1.
  EXPECT_EQ(a.success_steps.count, 2);
  EXPECT_DOUBLE_EQ(a.success_steps.mean, 15.0);
  EXPECT_DOUBLE_EQ(a.success_steps.std, 5.0);
  EXPECT_DOUBLE_EQ(a.success_path_length_m.mean, 3.0);
  EXPECT_DOUBLE_EQ(a.success_energy.max, 200.0);
}

TEST(Metrics, SummarizeSkipsNonFiniteValuesAndAnEmptyBatchIsNaN) {
  const Summary s = summarize({3.0, kNaN, -kInf, 5.0, kInf});
  EXPECT_EQ(s.count, 2);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.std, 1.0);
  EXPECT_DOUBLE_EQ(s.min, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  const Summary one = summarize({7.0});
  EXPECT_EQ(one.std, 0.0);
  const Summary none = summarize({});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.std) && std::isnan(none.min) &&
              std::isnan(none.max));

  const AggregateMetrics a = aggregate({});
  EXPECT_EQ(a.episodes, 0);
  EXPECT_TRUE(std::isnan(a.success_rate));
  EXPECT_EQ(a.steps.count, 0);
}

// ---- JSON and text -------------------------------------------------------------

TEST(Metrics, JsonRoundTripWritesNonFiniteAsNull) {
  Table t = episode(4);
  set_column(t, "x", {0, 3, 6, 9, 12});
  set_column(t, "y", {0, 4, 8, 12, 16});
  set_column(t, "snr_max", {kTh - 1, kTh + 1, kTh - 1, kTh + 1, kTh + 1});
  set_column(t, "clearance_C1", {kInf, 2.0, kInf, kInf, kInf});
  set_column(t, "min_clearance", {kInf, 2.0, kInf, kInf, kInf});
  set_end(t, EpisodeEnd::reached_target);
  const EpisodeMetrics m = compute_metrics(t, kTh);
  Table never = episode(2);
  set_column(never, "snr_max", {0, 0, 0});
  set_end(never, EpisodeEnd::step_limit);
  const std::vector<EpisodeMetrics> eps = {m, compute_metrics(never, kTh)};
  const AggregateMetrics agg = aggregate(eps);

  const std::string text = metrics_json(eps, agg, {{"policy", "runs/a/policy.bin"}, {"seed", "7"}});
  EXPECT_NE(text.find("\n  \"context\""), std::string::npos) << "2-space pretty print";
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["context"]["policy"], "runs/a/policy.bin");
  EXPECT_EQ(j["context"]["seed"], "7");
  ASSERT_EQ(j["episodes"].size(), 2u);

  const nlohmann::json& e0 = j["episodes"][0];
  EXPECT_EQ(e0["index"], 0);
  EXPECT_EQ(e0["end"], "reached_target");
  EXPECT_EQ(e0["success"], true);
  EXPECT_EQ(e0["collision"], false);
  EXPECT_EQ(e0["steps"], 4);
  EXPECT_DOUBLE_EQ(e0["path_length_m"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(e0["snr_fraction_above"].get<double>(), 0.75);
  EXPECT_EQ(e0["snr_settle_step"], 3);
  EXPECT_DOUBLE_EQ(e0["min_clearance_m"].get<double>(), 2.0);
  ASSERT_EQ(e0["clearance"].size(), 2u);
  EXPECT_EQ(e0["clearance"][0]["name"], "C1");
  EXPECT_DOUBLE_EQ(e0["clearance"][0]["min_clearance_m"].get<double>(), 2.0);
  EXPECT_TRUE(e0["clearance"][1]["min_clearance_m"].is_null());  // inf: never in range
  EXPECT_TRUE(e0["final_distance_m"].is_null());                 // NaN: no target

  const nlohmann::json& e1 = j["episodes"][1];
  EXPECT_EQ(e1["end"], "step_limit");
  EXPECT_TRUE(e1["min_clearance_m"].is_null());
  EXPECT_TRUE(e1["snr_settle_step"].is_null());
  EXPECT_DOUBLE_EQ(e1["snr_fraction_above"].get<double>(), 0.0);

  const nlohmann::json& a = j["aggregate"];
  EXPECT_EQ(a["episodes"], 2);
  EXPECT_DOUBLE_EQ(a["success_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(a["timeout_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(a["steps"]["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(a["steps"]["std"].get<double>(), 1.0);
  EXPECT_EQ(a["min_clearance_m"]["count"], 1);
  EXPECT_EQ(a["final_distance_m"]["count"], 0);
  EXPECT_TRUE(a["final_distance_m"]["mean"].is_null());

  // The single-object writers agree with the document.
  EXPECT_EQ(nlohmann::json::parse(to_json(agg)), a);
  nlohmann::json e0_alone = nlohmann::json::parse(to_json(m));
  e0_alone["index"] = 0;
  EXPECT_EQ(e0_alone, e0);
}

TEST(Metrics, TableShowsTwentyRowsThenTheRestAndTheAggregate) {
  std::vector<EpisodeMetrics> eps;
  for (int i = 0; i < 25; ++i)
    eps.push_back(ended(i % 5 == 0 ? EpisodeEnd::collision : EpisodeEnd::reached_target));
  const std::string text = format_table(eps, aggregate(eps));
  std::vector<std::string> lines;
  std::istringstream is(text);
  for (std::string line; std::getline(is, line);) lines.push_back(line);
  // header + 20 episodes + "... 5 more" + mean + std + rates.
  ASSERT_EQ(lines.size(), 25u) << text;
  EXPECT_THAT(lines[0], HasSubstr("snr_above"));
  EXPECT_THAT(lines[1], HasSubstr("collision"));
  EXPECT_THAT(lines[2], HasSubstr("reached_target"));
  EXPECT_EQ(lines[21], "... 5 more episodes");
  EXPECT_THAT(lines[22], HasSubstr("mean"));
  EXPECT_THAT(lines[23], HasSubstr("std"));
  EXPECT_EQ(lines[24],
            "25 episodes: success 80.0%, collision 20.0%, timeout 0.0%, out_of_bounds 0.0%, "
            "non_finite 0.0%");
  // Fixed width: every episode line is as long as the header.
  for (int i = 1; i <= 20; ++i)
    EXPECT_EQ(lines[static_cast<std::size_t>(i)].size(), lines[0].size()) << lines[i];
  // min_clearance is inf in these quiet episodes.
  EXPECT_THAT(lines[1], HasSubstr("inf"));

  const std::string few = format_table({eps[0]}, aggregate({eps[0]}));
  EXPECT_EQ(few.find("more episodes"), std::string::npos);
}

}  // namespace
}  // namespace auvplan::eval
