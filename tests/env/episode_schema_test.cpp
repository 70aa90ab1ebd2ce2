#include "auvplan/env/episode_schema.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "auvplan/core/error.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/files.hpp"

namespace auvplan::env {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Every name a log can hold: the single columns, one member of each family and the actor columns.
std::vector<std::string> every_name() {
  std::vector<std::string> all(kEpisodeColumnNames.begin(), kEpisodeColumnNames.end());
  for (std::string_view p : kEpisodeFamilyPrefixes) all.push_back(std::string(p) + "X1");
  all.insert(all.end(), kActorColumns.begin(), kActorColumns.end());
  return all;
}

TEST(EpisodeSchema, EveryColumnNameIsUnique) {
  const std::vector<std::string> all = every_name();
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  // A family prefix never swallows a single column or another family's member.
  for (std::string_view p : kEpisodeFamilyPrefixes) {
    for (std::string_view n : kEpisodeColumnNames)
      EXPECT_FALSE(n.starts_with(p)) << n << " vs " << p;
    for (std::string_view a : kActorColumns) EXPECT_FALSE(a.starts_with(p)) << a << " vs " << p;
    for (std::string_view q : kEpisodeFamilyPrefixes) {
      if (p != q) {
        EXPECT_FALSE(q.starts_with(p)) << q << " vs " << p;
      }
    }
  }
  // A header with named and defaulted members has no duplicates either.
  const std::vector<std::string> h = episode_header({"B1", "", "B3"}, {"C1", "", "S1"});
  EXPECT_EQ(std::set<std::string>(h.begin(), h.end()).size(), h.size());
  EXPECT_EQ(h.size(), kEpisodeColumnCount + 2 * 3 + 3 * 3);
}

TEST(EpisodeSchema, HeaderIsTheDocumentedLayout) {
  // clang-format off
  const std::vector<std::string> expected = {
      "k", "t", "x", "y", "z", "psi", "u", "v", "w", "r",
      "tau_cmd_u", "tau_cmd_v", "tau_cmd_w", "tau_cmd_r", "tau_u", "tau_v", "tau_w", "tau_r",
      "F1", "F2", "F3", "F4", "F5", "F6", "sat1", "sat2", "sat3", "sat4", "sat5", "sat6",
      "min_clearance", "collision", "out_of_bounds",
      "snr_true_B1", "snr_true_B2", "snr_pred_B1", "snr_pred_B2", "snr_max",
      "theta_h_C1", "theta_h_O2", "theta_v_C1", "theta_v_O2", "clearance_C1", "clearance_O2",
      "sonar_range", "reward_track", "reward_avoid", "reward_comm", "reward_terminal", "reward", "end"};
  // clang-format on
  EXPECT_EQ(episode_header({"B1", ""}, {"C1", ""}), expected);
  EXPECT_EQ(default_buoy_name(0), "B1");
  EXPECT_EQ(default_obstacle_name(4), "O5");
}

TEST(EpisodeSchema, EndRoundTripsThroughItsIntegerCode) {
  const EpisodeEnd all[] = {EpisodeEnd::running,    EpisodeEnd::reached_target,
                            EpisodeEnd::collision,  EpisodeEnd::out_of_bounds,
                            EpisodeEnd::step_limit, EpisodeEnd::non_finite};
  ASSERT_EQ(std::size(all), static_cast<std::size_t>(kEpisodeEndCount));
  for (int code = 0; code < kEpisodeEndCount; ++code) {
    const EpisodeEnd e = all[code];
    EXPECT_EQ(end_code(e), static_cast<double>(code)) << to_string(e);
    EXPECT_EQ(episode_end_from_code(end_code(e), 0), e) << to_string(e);
  }
}

TEST(EpisodeSchema, BadEndCodeIsRefusedNamingTheRow) {
  for (double bad : {-1.0, 6.0, 7.0, 1.5, kNaN, std::numeric_limits<double>::infinity()}) {
    try {
      episode_end_from_code(bad, 12);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(),
                  HasSubstr("row 12 column 'end': expected an EpisodeEnd code 0..5, got"));
    }
  }
  // Through a row view, the row is the table's.
  Table t;
  t.header = {"k", "end"};
  t.rows = {{0, 0}, {1, 9}};
  const EpisodeTableView view(t);
  EXPECT_EQ(view.row(0).end(), EpisodeEnd::running);
  try {
    view.row(1).end();
    ADD_FAILURE() << "accepted code 9";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("row 1 column 'end': expected an EpisodeEnd code 0..5, got 9"));
  }
}

TEST(EpisodeSchema, ColumnsResolveByNameAndFamiliesInHeaderOrder) {
  const EpisodeColumns c({"t", "clearance_S1", "x", "clearance_C1", "clearance_", "extra", "x"});
  EXPECT_EQ(c.index(EpisodeColumn::t), 0u);
  EXPECT_EQ(c.index(EpisodeColumn::x), 2u);  // the first of two, as Table::column
  EXPECT_FALSE(c.has(EpisodeColumn::psi));
  EXPECT_EQ(c.index(EpisodeColumn::psi), EpisodeColumns::kMissing);
  EXPECT_EQ(c.family(EpisodeFamily::clearance), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(c.members(EpisodeFamily::clearance), (std::vector<std::string>{"S1", "C1"}));
  EXPECT_TRUE(c.family(EpisodeFamily::snr_true).empty());
  EXPECT_EQ(c.first_missing({EpisodeColumn::t, EpisodeColumn::psi, EpisodeColumn::k}),
            EpisodeColumn::psi);
  EXPECT_EQ(c.first_missing({EpisodeColumn::t, EpisodeColumn::x}), std::nullopt);
}

TEST(EpisodeSchema, RowViewReadsAWrittenEpisodeBack) {
  AuvEnv env(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, EnvParams{});
  Eigen::VectorXf obs(env.observation_size());
  env.reset(3, obs);
  EpisodeLog log(env, {"B1", "B2", "B3"}, {"extra"});
  log.record(env, {0.5});
  std::vector<StepInfo> infos = {env.info()};
  std::vector<Vec4> poses = {env.simulator().state().eta};
  for (int k = 0; k < 8; ++k) {
    env.step_tau(Vec4(30.0, 0.0, 20.0, 5.0), obs);
    log.record(env, {0.5 + k});
    infos.push_back(env.info());
    poses.push_back(env.simulator().state().eta);
  }
  const std::string path = test::fresh_test_dir("episode_schema") + "/ep.csv";
  io::write_csv(path, log.table());
  const Table back = io::read_csv(path, /*allow_infinite=*/true);
  ASSERT_EQ(back.header, log.table().header);
  ASSERT_EQ(back.rows.size(), 9u);

  const EpisodeTableView view(back);
  const std::size_t buoys = env.simulator().scenario().buoys.size();
  const std::size_t obstacles = env.simulator().scenario().obstacles.size();
  ASSERT_EQ(view.columns().family(EpisodeFamily::snr_pred).size(), buoys);
  ASSERT_EQ(view.columns().family(EpisodeFamily::theta_v).size(), obstacles);
  EXPECT_EQ(view.columns().members(EpisodeFamily::snr_true),
            (std::vector<std::string>{"B1", "B2", "B3"}));
  for (std::size_t i = 0; i < view.rows(); ++i) {
    const EpisodeRow r = view.row(i);
    const StepInfo& in = infos[i];
    // The CSV holds the shortest text that reads back to the same double.
    EXPECT_EQ(r[EpisodeColumn::k], static_cast<double>(i));
    EXPECT_EQ(r[EpisodeColumn::x], poses[i](0));
    EXPECT_EQ(r[EpisodeColumn::psi], poses[i](3));
    EXPECT_EQ(r[EpisodeColumn::snr_max], in.snr_max_db);
    EXPECT_EQ(r[EpisodeColumn::reward], in.reward.total);
    EXPECT_EQ(r[EpisodeColumn::reward_track], in.reward.track);
    EXPECT_EQ(r.end(), in.end);
    for (std::size_t j = 0; j < buoys; ++j) {
      EXPECT_EQ(r.member(EpisodeFamily::snr_true, j), in.snr_true_db[j]);
      EXPECT_EQ(r.member(EpisodeFamily::snr_pred, j), in.snr_pred_db[j]);
    }
    for (std::size_t o = 0; o < obstacles; ++o) {
      EXPECT_EQ(r.member(EpisodeFamily::theta_h, o), in.parallax[o].theta_h);
      EXPECT_EQ(r.member(EpisodeFamily::theta_v, o), in.parallax[o].theta_v);
    }
    // Every cell equals the in-memory table's, and the extra column sits last.
    for (std::size_t c = 0; c < back.header.size(); ++c) {
      const double a = back.rows[i][c], b = log.table().rows[i][c];
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << back.header[c] << " row " << i;
    }
    EXPECT_EQ(back.rows[i].back(), i == 0 ? 0.5 : 0.5 + static_cast<double>(i - 1));
  }
  EXPECT_EQ(view.column(EpisodeColumn::t).size(), 9u);
}

}  // namespace
}  // namespace auvplan::env
