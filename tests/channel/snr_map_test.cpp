#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "auvplan/channel/snr_map.hpp"
#include "support/paper.hpp"
#include "support/tolerance.hpp"

namespace auvplan::channel {
namespace {

using test::kPaperBuoys;

TEST(SnrMap, GridShapeAndCellPositions) {
  const GridSpec g;  // 0..10 x 0..10 at 0.1 m
  EXPECT_EQ(grid_cols(g), 101);
  EXPECT_EQ(grid_rows(g), 101);
  GridSpec h{0.0, 1.0, -2.0, 2.0, -1.0, 0.3};  // x: 0, .3, .6, .9; y: -2, -1.7, ..., 1.9
  EXPECT_EQ(grid_cols(h), 4);
  EXPECT_EQ(grid_rows(h), 14);
  const Eigen::MatrixXd m =
      snr_map(h, [](const Vec3& p) { return 100.0 * p.x() + p.y() + 1000.0 * p.z(); });
  ASSERT_EQ(m.rows(), 14);
  ASSERT_EQ(m.cols(), 4);
  EXPECT_NEAR(m(0, 0), -1002.0, test::tol::kAccumulated);
  EXPECT_NEAR(m(13, 3), 90.0 + 1.9 - 1000.0, test::tol::kAccumulated);
  EXPECT_NEAR(m(2, 1), 30.0 - 1.4 - 1000.0, test::tol::kAccumulated);
}

TEST(SnrMap, ChannelAndPredictorMapsAgreeWithPointQueries) {
  const Channel ch(ChannelParams{}, kPaperBuoys, 1);
  PredictorParams p;
  p.trend = TrendMode::fixed;
  MultiBuoyPredictor mp(p, kPaperBuoys, 4);
  mp.fit({});
  const GridSpec g{0, 10, 0, 10, -1, 0.5};
  const Eigen::MatrixXd true_map = snr_map(g, ch);
  const Eigen::MatrixXd pred_map = snr_map(g, mp);
  for (int r = 0; r < true_map.rows(); ++r)
    for (int c = 0; c < true_map.cols(); ++c) {
      const Vec3 x(0.5 * c, 0.5 * r, -1.0);
      EXPECT_EQ(true_map(r, c), ch.max_mean_snr(x).snr_db);
      EXPECT_EQ(pred_map(r, c), mp.predict_max(x).snr_db);
    }
  // Cell (19, 20) is (10, 9.5, -1), 1 m under buoy 3: the fixed-theta prediction is 50 dB.
  EXPECT_NEAR(pred_map(19, 20), 50.0, test::tol::kDouble);
}

TEST(SnrMap, CsvHasHeaderOneLinePerCellAndRestoresStreamState) {
  const GridSpec g{0, 1, 0, 0.5, -2, 0.5};  // 3 x 2 cells
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6.25;
  std::ostringstream os;
  os.precision(3);
  write_snr_map_csv(os, g, m);
  EXPECT_EQ(
      os.str(),
      "x,y,z,snr_db\n0,0,-2,1\n0.5,0,-2,2\n1,0,-2,3\n0,0.5,-2,4\n0.5,0.5,-2,5\n1,0.5,-2,6.25\n");
  EXPECT_EQ(os.precision(), 3);
  const Eigen::MatrixXd wrong(3, 2);
  EXPECT_THROW(write_snr_map_csv(os, g, wrong), ConfigError);
  GridSpec bad = g;
  bad.resolution = -1;
  EXPECT_THROW(snr_map(bad, [](const Vec3&) { return 0.0; }), ConfigError);
}

}  // namespace
}  // namespace auvplan::channel
