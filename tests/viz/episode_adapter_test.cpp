#include "auvplan/viz/episode_adapter.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auvplan/viz/figures.hpp"
#include "synthetic.hpp"

namespace auvplan::viz {
namespace {

using test::kInf;
using ::testing::HasSubstr;

/// A log with the columns env::EpisodeLog writes for two buoys and two
/// obstacles (plus a policy output), in its column order.
Table sample_log(int n = 40) {
  Table t;
  // clang-format off
  t.header = {"k", "t", "x", "y", "z", "psi", "u", "tau_cmd_u", "tau_u", "tau_v", "tau_w", "tau_r",
              "min_clearance", "snr_true_B1", "snr_true_B2", "snr_pred_B1", "snr_pred_B2",
              "snr_max", "theta_h_S1", "clearance_S1", "clearance_C1", "reward", "end",
              "policy_raw_0"};
  for (int k = 0; k < n; ++k) {
    const double s = 0.1 * k;
    const double c1 = k < n / 2 ? kInf : 3.0 - 0.05 * k;
    t.rows.push_back({static_cast<double>(k), s, s, 0.5 * s, -3 + 0.05 * s, 0.01 * k, 0.2, 1.0 * k,
                      10 + s, -s, 2.0, 0.1,
                      1.5, 30 - s, 28 - s, 31 - s, 27 - s,
                      31 - s, 0.0, 2.0 - 0.01 * k, c1, -0.1, 0.0,
                      0.5});
  }
  // clang-format on
  return t;
}

TEST(EpisodeAdapter, TakesEachPanelsColumns) {
  const Table t = sample_log();
  const EpisodeView v = episode_view(t);
  ASSERT_EQ(v.t.size(), 40u);
  EXPECT_EQ(v.t[3], 0.30000000000000004);
  EXPECT_EQ(v.x[10], t.rows[10][2]);
  EXPECT_EQ(v.y[10], t.rows[10][3]);
  EXPECT_EQ(v.z[10], t.rows[10][4]);
  EXPECT_EQ(v.psi[10], t.rows[10][5]);
  // Predicted SNR per buoy (Fig. 9(d)) and SNR_max.
  ASSERT_EQ(v.snr_db.rows(), 40);
  ASSERT_EQ(v.snr_db.cols(), 2);
  EXPECT_EQ(v.buoy_names, (std::vector<std::string>{"B1", "B2"}));
  EXPECT_EQ(v.snr_db(10, 0), 31 - 1.0);
  EXPECT_EQ(v.snr_db(10, 1), 27 - 1.0);
  ASSERT_EQ(v.snr_max_db.size(), 40);
  EXPECT_EQ(v.snr_max_db(10), 31 - 1.0);
  // Clearance per obstacle, +inf kept (out of range).
  ASSERT_EQ(v.clearance.cols(), 2);
  EXPECT_EQ(v.obstacle_names, (std::vector<std::string>{"S1", "C1"}));
  EXPECT_EQ(v.clearance(0, 1), kInf);
  EXPECT_EQ(v.clearance(30, 1), 3.0 - 0.05 * 30);
  // The achieved wrench, not the commanded one.
  ASSERT_EQ(v.tau.rows(), 40);
  ASSERT_EQ(v.tau.cols(), 4);
  EXPECT_EQ(v.tau(10, 0), 10 + 1.0);
  EXPECT_EQ(v.tau(10, 1), -1.0);
  EXPECT_EQ(v.tau(10, 3), 0.1);
  EXPECT_EQ(v.snr_threshold_db, 25.0);
  EXPECT_TRUE(validate(v).empty());
}

TEST(EpisodeAdapter, OptionsPickTrueSnrThresholdAndName) {
  EpisodeViewOptions o;
  o.snr = EpisodeSnr::true_mean;
  o.snr_threshold_db = 18.0;
  o.name = "demo";
  const EpisodeView v = episode_view(sample_log(), o);
  EXPECT_EQ(v.snr_db(10, 0), 30 - 1.0);
  EXPECT_EQ(v.snr_db(10, 1), 28 - 1.0);
  EXPECT_EQ(v.snr_threshold_db, 18.0);
  EXPECT_EQ(v.name, "demo");
}

TEST(EpisodeAdapter, UnloggedSignalsAreEmptyAndMissingPoseIsNamed) {
  Table t;
  t.header = {"t", "x", "y", "z", "psi", "tau_u"};
  t.rows = {{0, 0, 0, -3, 0, 1}, {0.1, 0.1, 0, -3, 0, 1}};
  const EpisodeView v = episode_view(t);
  EXPECT_EQ(v.snr_db.size(), 0);
  EXPECT_EQ(v.clearance.size(), 0);
  EXPECT_EQ(v.tau.size(), 0);  // only one of the four components
  EXPECT_EQ(v.snr_max_db.size(), 0);
  EXPECT_TRUE(validate(v).empty());
  t.header[4] = "yaw";
  try {
    episode_view(t);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("column 'psi' is missing"));
  }
  t.header[4] = "psi";
  t.rows[1].pop_back();
  EXPECT_THROW(episode_view(t), ConfigError);
}

TEST(EpisodeAdapter, TheFigureDrawsEveryPanel) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  const Figure f = render_episode(s, episode_view(sample_log()), &h);
  ASSERT_EQ(f.panels.size(), 6u);
  EXPECT_EQ(f.image.width, 1600);
}

}  // namespace
}  // namespace auvplan::viz
