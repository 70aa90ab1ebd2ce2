#include "auvplan/env/replay.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "auvplan/io/files.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/tolerance.hpp"

namespace auvplan::env {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTolerance = 1e-9;
constexpr std::uint64_t kSeed = 5;
const std::vector<std::string> kBuoys = {"B1", "B2", "B3"};

AuvEnv paper_env() {
  return AuvEnv(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, EnvParams{});
}

/// Climb, turn and surge: 60 steps that pass near obstacles (finite and
/// infinite clearances both appear) without touching one.
std::vector<Vec4> actions() {
  std::vector<Vec4> a;
  for (int k = 0; k < 60; ++k)
    a.emplace_back(k < 20 ? 0.0 : 30.0, 0.0, k < 30 ? 40.0 : 0.0, k < 20 ? 8.0 : 0.0);
  return a;
}

/// Straight ahead at the start's depth: into column C2 at x = 2.3 within 100 steps.
std::vector<Vec4> into_c2() { return std::vector<Vec4>(100, Vec4(40.0, 0.0, 0.0, 0.0)); }

/// One folder per test: ctest -j runs the tests in parallel processes.
class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(AUVPLAN_TEST_TMP) / "replay" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    io::make_directories(dir_.string());
  }
  /// A rollout written as simulate writes it and read back as replay reads it.
  Table recorded(const std::vector<Vec4>& a, bool through_contact = false) {
    AuvEnv env = paper_env();
    const RolloutResult r = rollout(env, kSeed, a, kBuoys, through_contact);
    const std::string path = (dir_ / "ep.csv").string();
    io::write_csv(path, r.log);
    return io::read_csv(path, /*allow_infinite=*/true);
  }
  ReplayResult replay(const Table& t, bool through_contact = false) {
    AuvEnv env = paper_env();
    return replay_episode(env, t, kSeed, kBuoys, through_contact, kTolerance);
  }
  fs::path dir_;
};

TEST(ReplayDeviation, InfinitiesMatchAndNanNeverDoes) {
  EXPECT_EQ(replay_deviation(1.0, 1.5), 0.5);
  EXPECT_EQ(replay_deviation(-2.0, -2.0), 0.0);
  EXPECT_EQ(replay_deviation(kInf, kInf), 0.0);
  EXPECT_EQ(replay_deviation(kInf, 3.0), kInf);
  EXPECT_EQ(replay_deviation(kInf, -kInf), kInf);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(replay_deviation(nan, nan), kInf);
  EXPECT_EQ(replay_deviation(nan, 0.0), kInf);
}

TEST_F(Replay, ARolloutReplaysExactly) {
  const Table t = recorded(actions());
  ASSERT_EQ(t.rows.size(), 61u);
  // The log holds out-of-range (+inf) clearances: inf == inf must count as a match.
  bool any_inf = false;
  for (const auto& row : t.rows)
    for (double v : row) any_inf = any_inf || std::isinf(v);
  EXPECT_TRUE(any_inf);
  const ReplayResult r = replay(t);
  EXPECT_EQ(r.max_deviation, 0.0);
  EXPECT_EQ(r.worst_column, "");
  EXPECT_EQ(r.worst_row, -1);
  EXPECT_EQ(r.first_row_over, -1);
  EXPECT_TRUE(r.same_end);
  EXPECT_TRUE(r.reproduces);
  EXPECT_EQ(r.steps, 60);
  EXPECT_EQ(r.end, EpisodeEnd::running);
  EXPECT_EQ(r.log.header, t.header);
  EXPECT_EQ(r.log.rows.size(), t.rows.size());
}

TEST_F(Replay, APerturbedValueIsFoundAtItsRowAndColumn) {
  Table t = recorded(actions());
  const auto x = static_cast<std::size_t>(t.column("x"));
  t.rows[5][x] += 1e-3;
  const ReplayResult r = replay(t);
  EXPECT_NEAR(r.max_deviation, 1e-3, test::tol::kDouble);
  EXPECT_EQ(r.worst_column, "x");
  EXPECT_EQ(r.worst_row, 5);
  EXPECT_EQ(r.first_column_over, "x");
  EXPECT_EQ(r.first_row_over, 5);
  EXPECT_TRUE(r.same_end);
  EXPECT_FALSE(r.reproduces);
  // Within a looser tolerance it reproduces.
  AuvEnv env = paper_env();
  EXPECT_TRUE(replay_episode(env, t, kSeed, kBuoys, false, 2e-3).reproduces);
}

TEST_F(Replay, ANanCellIsAnInfiniteDeviation) {
  Table t = recorded(actions());
  t.rows[7][static_cast<std::size_t>(t.column("reward"))] =
      std::numeric_limits<double>::quiet_NaN();
  const ReplayResult r = replay(t);
  EXPECT_EQ(r.max_deviation, kInf);
  EXPECT_EQ(r.worst_column, "reward");
  EXPECT_EQ(r.worst_row, 7);
  EXPECT_FALSE(r.reproduces);
}

TEST_F(Replay, ADroppedRowFails) {
  Table t = recorded(actions());
  t.rows.erase(t.rows.begin() + 10);
  const ReplayResult r = replay(t);
  EXPECT_FALSE(r.reproduces);
  EXPECT_GT(r.max_deviation, kTolerance);
  // The step counter of row 10 is the first to differ (the recording skips a step).
  EXPECT_EQ(r.first_column_over, "k");
  EXPECT_EQ(r.first_row_over, 10);
}

TEST_F(Replay, AReplayThatStopsEarlyFailsOnTheRowCount) {
  // Recorded through the contact with C2; replayed with the contact ending it.
  const Table t = recorded(into_c2(), /*through_contact=*/true);
  ASSERT_EQ(t.rows.size(), 101u);
  const ReplayResult r = replay(t, /*through_contact=*/false);
  EXPECT_EQ(r.end, EpisodeEnd::collision);
  EXPECT_LT(r.log.rows.size(), t.rows.size());
  EXPECT_EQ(r.max_deviation, kInf);
  EXPECT_EQ(r.worst_column, "rows");
  EXPECT_EQ(r.worst_row, static_cast<int>(r.log.rows.size()));
  EXPECT_FALSE(r.reproduces);
  // With the recording's own rule it reproduces.
  EXPECT_TRUE(replay(t, /*through_contact=*/true).reproduces);
}

TEST_F(Replay, ExtraColumnsAreNotCompared) {
  Table t = recorded(actions());
  t.header.push_back("policy_raw_0");
  for (auto& row : t.rows) row.push_back(0.25);
  EXPECT_TRUE(replay(t).reproduces);
}

TEST_F(Replay, MissingColumnsAreNamed) {
  Table t = recorded(actions());
  Table no_tau = t;
  no_tau.header[static_cast<std::size_t>(t.column("tau_cmd_v"))] = "tau_cmd_q";
  try {
    replay(no_tau);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("column 'tau_cmd_v' is missing"));
  }
  Table no_snr = t;
  no_snr.header[static_cast<std::size_t>(t.column("snr_pred_B2"))] = "snr_pred_X";
  try {
    replay(no_snr);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("column 'snr_pred_B2' is missing"));
  }
  Table empty = t;
  empty.rows.clear();
  EXPECT_THROW(replay(empty), ConfigError);
  AuvEnv env = paper_env();
  EXPECT_THROW(replay_episode(env, t, kSeed, kBuoys, false, -1.0), ConfigError);
}

TEST_F(Replay, RecordedActionsAreRowsOneToN) {
  const Table t = recorded(actions());
  const std::vector<Vec4> a = recorded_actions(t);
  ASSERT_EQ(a.size(), 60u);
  EXPECT_EQ(a[0], actions()[0]);
  EXPECT_EQ(a[59], actions()[59]);
}

}  // namespace
}  // namespace auvplan::env
