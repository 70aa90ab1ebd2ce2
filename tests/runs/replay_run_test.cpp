#include "auvplan/runs/replay_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "auvplan/channel/snr_map.hpp"
#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/viz/scene_adapter.hpp"
#include "support/files.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::kConfigs;

/// A 25-step open-loop episode written as simulate writes it: DIR/ep.csv and DIR/ep.meta.yaml.
std::string record(const std::string& dir) {
  const io::ScenarioFile scenario = io::load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  io::RunConfig config;
  env::AuvEnv e(config.vehicle, scenario.scenario, scenario.channel, config.env);
  const env::RolloutResult r =
      env::rollout(e, 8, std::vector<Vec4>(25, Vec4(30.0, 0.0, 20.0, 3.0)), scenario.buoy_names);
  const std::string csv = dir + "/ep.csv";
  io::write_csv(csv, r.log);
  io::EpisodeMeta meta;
  meta.source = "simulate";
  meta.seed = 8;
  meta.max_steps = config.env.max_steps;
  meta.config_yaml = io::to_yaml(config);
  meta.scenario_yaml = io::to_yaml(scenario);
  io::write_episode_meta(io::episode_meta_path(csv), meta);
  return csv;
}

TEST(ReplayRecording, ReproducesARecordingFromItsFilesAndDrawsIt) {
  const std::string dir = test::fresh_test_dir("replay_run");
  const std::string csv = record(dir);
  const ReplayRun run = replay_recording(csv, "", 1e-9);
  EXPECT_TRUE(run.result.reproduces) << run.result.worst_column;
  EXPECT_EQ(run.result.steps, 25);
  EXPECT_EQ(run.recorded_rows, 26u);
  EXPECT_EQ(run.meta.seed, 8u);
  EXPECT_EQ(run.result.max_deviation, 0.0);

  EXPECT_TRUE(write_replay_figures(run, "ep", "", "").empty());
  const std::string png = dir + "/figures/new/ep.png";
  EXPECT_EQ(write_replay_figures(run, "ep", png, ""), std::vector<std::string>{png});
  EXPECT_GT(fs::file_size(png), 10000u);
}

TEST(ReplayRecording, NamesAMissingMetadataFileAndPrefixesReplayErrorsWithTheCsv) {
  const std::string dir = test::fresh_test_dir("replay_run");
  const std::string csv = record(dir);
  try {
    replay_recording(csv, dir + "/other.meta.yaml", 1e-9);
    ADD_FAILURE() << "no error for a missing metadata file";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("other.meta.yaml: no such file; replay needs the metadata"));
  }
  // A recording without the commanded wrench is no episode log.
  Table t = io::read_csv(csv, true);
  const auto c = static_cast<std::size_t>(t.column("tau_cmd_w"));
  t.header.erase(t.header.begin() + static_cast<std::ptrdiff_t>(c));
  for (auto& row : t.rows) row.erase(row.begin() + static_cast<std::ptrdiff_t>(c));
  const std::string broken = dir + "/broken.csv";
  io::write_csv(broken, t);
  try {
    replay_recording(broken, io::episode_meta_path(csv), 1e-9);
    ADD_FAILURE() << "no error for a CSV without tau_cmd_w";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(broken + ": column 'tau_cmd_w' is missing"));
  }
  // A tampered cell is found, not thrown.
  Table tampered = io::read_csv(csv, true);
  tampered.rows[5][static_cast<std::size_t>(tampered.column("x"))] += 1e-3;
  io::write_csv(dir + "/tampered.csv", tampered);
  const ReplayRun run = replay_recording(dir + "/tampered.csv", io::episode_meta_path(csv), 1e-9);
  EXPECT_FALSE(run.result.reproduces);
  EXPECT_EQ(run.result.first_column_over, "x");
  EXPECT_EQ(run.result.first_row_over, 5);
}

/// The heat map as `auvplan replay` built it itself before it moved into the library.
viz::HeatMap heat_map_as_the_app_built_it(const io::ScenarioFile& scenario,
                                          const env::AuvEnv& environment) {
  const auto& b = scenario.scenario.bounds;
  channel::GridSpec grid;
  grid.x_min = b.min.x(), grid.x_max = b.max.x(), grid.y_min = b.min.y(), grid.y_max = b.max.y();
  grid.z = scenario.scenario.target.position.z();
  grid.resolution = 0.1;
  std::ostringstream z;
  z << grid.z;
  return viz::heat_map(grid.x_min, grid.y_min, grid.resolution,
                       channel::snr_map(grid, environment.predictor()),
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
  EXPECT_EQ(got.values.cols(),
            static_cast<Eigen::Index>(std::floor((b.max.x() - b.min.x()) / 0.1 + 1e-9)) + 1);
  EXPECT_EQ(got.values.rows(),
            static_cast<Eigen::Index>(std::floor((b.max.y() - b.min.y()) / 0.1 + 1e-9)) + 1);
  EXPECT_EQ(got.x0, b.min.x());
  EXPECT_EQ(got.y0, b.min.y());
  for (const auto& [r, c] : {std::pair{0, 0}, std::pair{7, 31},
                             std::pair{static_cast<int>(got.values.rows()) - 1,
                                       static_cast<int>(got.values.cols()) - 1}}) {
    const Vec3 p(b.min.x() + c * 0.1, b.min.y() + r * 0.1, z);
    EXPECT_EQ(got.values(r, c), e.predictor().predict_max(p).snr_db) << r << ", " << c;
  }
  EXPECT_NE(got.label.find("predicted SNR_max at z = "), std::string::npos);
}

}  // namespace
}  // namespace auvplan::runs
