#include "auvplan/runs/replay_figures.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "auvplan/channel/snr_map.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/viz/scene_adapter.hpp"

namespace auvplan::runs {
namespace {

const std::string kConfigs = std::string(AUVPLAN_SOURCE_DIR) + "/configs";

/// The heat map as `auvplan replay` built it itself before it moved into the library.
viz::HeatMap heat_map_as_the_app_built_it(const io::ScenarioFile& scenario, const env::AuvEnv& environment) {
  const auto& b = scenario.scenario.bounds;
  channel::GridSpec grid;
  grid.x_min = b.min.x(), grid.x_max = b.max.x(), grid.y_min = b.min.y(), grid.y_max = b.max.y();
  grid.z = scenario.scenario.target.position.z();
  grid.resolution = 0.1;
  std::ostringstream z;
  z << grid.z;
  return viz::heat_map(grid.x_min, grid.y_min, grid.resolution, channel::snr_map(grid, environment.predictor()),
                       "predicted SNR_max at z = " + z.str() + " m [dB]");
}

TEST(ReplayHeatMap, IsThePredictorsMapAtTheTargetDepthAsTheAppDrewIt) {
  const io::ScenarioFile scenario = io::load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  io::RunConfig config;
  env::AuvEnv e(config.vehicle, scenario.scenario, scenario.channel, config.env);
  Eigen::VectorXf obs(e.observation_size());
  e.reset(4, obs);
  for (int k = 0; k < 30; ++k) e.step_tau(Vec4(30.0, 0.0, 20.0, 3.0), obs);

  const viz::HeatMap got = replay_heat_map(scenario.scenario, e.predictor());
  const viz::HeatMap want = heat_map_as_the_app_built_it(scenario, e);
  EXPECT_EQ(got.values, want.values);
  EXPECT_EQ(got.x0, want.x0);
  EXPECT_EQ(got.x1, want.x1);
  EXPECT_EQ(got.y0, want.y0);
  EXPECT_EQ(got.y1, want.y1);
  EXPECT_EQ(got.label, want.label);

  // Independently: 0.1 m nodes over the bounds, each the predictor's SNR_max there.
  const auto& b = scenario.scenario.bounds;
  const double z = scenario.scenario.target.position.z();
  EXPECT_EQ(got.values.cols(), static_cast<Eigen::Index>(std::floor((b.max.x() - b.min.x()) / 0.1 + 1e-9)) + 1);
  EXPECT_EQ(got.values.rows(), static_cast<Eigen::Index>(std::floor((b.max.y() - b.min.y()) / 0.1 + 1e-9)) + 1);
  EXPECT_EQ(got.x0, b.min.x());
  EXPECT_EQ(got.y0, b.min.y());
  for (const auto& [r, c] : {std::pair{0, 0}, std::pair{7, 31}, std::pair{static_cast<int>(got.values.rows()) - 1,
                                                                        static_cast<int>(got.values.cols()) - 1}}) {
    const Vec3 p(b.min.x() + c * 0.1, b.min.y() + r * 0.1, z);
    EXPECT_EQ(got.values(r, c), e.predictor().predict_max(p).snr_db) << r << ", " << c;
  }
  EXPECT_NE(got.label.find("predicted SNR_max at z = "), std::string::npos);
}

}  // namespace
}  // namespace auvplan::runs
