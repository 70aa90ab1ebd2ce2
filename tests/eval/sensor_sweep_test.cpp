// Fig. 10(e)-(h): the parallax grows with the vehicle's width, the sonar does not see it.

#include "auvplan/eval/sensor_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/vision/parallax.hpp"

namespace auvplan::eval {
namespace {

SensorSweepParams sweep_params() {
  SensorSweepParams p;
  p.widths = {0.34, 1.0, 2.0};
  p.distance_min = 1.0;
  p.distance_max = 4.0;
  p.samples = 7;
  return p;
}

TEST(SensorSweep, ParallaxGrowsWithWidthWhileTheSonarReadsTheSame) {
  const SensorSweepParams p = sweep_params();
  const std::vector<SensorReadingRow> rows = sensor_sweep(p);
  ASSERT_EQ(rows.size(), 21u);
  const std::size_t n = 7;
  for (std::size_t i = 0; i < n; ++i) {
    const SensorReadingRow &narrow = rows[i], &mid = rows[n + i], &wide = rows[2 * n + i];
    EXPECT_EQ(narrow.distance, wide.distance);
    EXPECT_GT(mid.theta_h, narrow.theta_h) << "at " << narrow.distance << " m";
    EXPECT_GT(wide.theta_h, mid.theta_h) << "at " << narrow.distance << " m";
    // The sonar and the vertical pair do not depend on the width, bit for bit.
    EXPECT_EQ(narrow.sonar_range, wide.sonar_range);
    EXPECT_EQ(narrow.theta_v, wide.theta_v);
    // The sphere is on the sonar's axis: its range is the distance from the transducer
    // (at body x = sonar.mount_x) to the nearest surface point.
    EXPECT_NEAR(wide.sonar_range, p.cameras.mount_x - p.sonar.mount_x + wide.distance, 1e-9);
  }
  // Farther obstacles give less parallax (for the 2 m vehicle the nearest points of a close
  // sphere fall outside Corollary 2's window, so its curve is not monotone there).
  for (std::size_t i = 1; i < n; ++i) EXPECT_LT(rows[n + i].theta_h, rows[n + i - 1].theta_h);
}

TEST(SensorSweep, NearestPointBoundsTheParallaxFromBelow) {
  // theta_H is the max over surface points, so at least the vergence angle of the sphere's
  // nearest point on the axis, 2 atan((B/2) / d) for a point d ahead of the baseline's centre
  // (an odd number of latitudes and an even number of longitudes put that point on the grid).
  SensorSweepParams p = sweep_params();
  p.widths = {1.0};
  p.surface.sphere_n_lat = 13;
  p.surface.sphere_n_lon = 24;
  for (const SensorReadingRow& r : sensor_sweep(p)) {
    const double on_axis = 2.0 * std::atan(0.5 / r.distance);
    EXPECT_GE(r.theta_h, on_axis - 1e-9) << "at " << r.distance << " m";
    EXPECT_LT(r.theta_h, on_axis * 1.5) << "at " << r.distance << " m";
  }
}

TEST(SensorSweep, BadParametersNameTheirKeys) {
  SensorSweepParams p = sweep_params();
  p.widths = {1.0, -2.0};
  p.samples = 1;
  p.distance_max = 0.5;
  const Issues issues = validate(p);
  const auto has = [&](const std::string& key) {
    for (const Issue& i : issues)
      if (i.path == key) return true;
    return false;
  };
  EXPECT_TRUE(has("widths[1]"));
  EXPECT_TRUE(has("samples"));
  EXPECT_TRUE(has("distance_max"));
  EXPECT_THROW(sensor_sweep(p), ConfigError);
  p = sweep_params();
  p.widths.assign(17, 1.0);
  EXPECT_TRUE(!validate(p).empty());
}

}  // namespace
}  // namespace auvplan::eval
