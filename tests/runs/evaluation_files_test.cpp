#include "auvplan/runs/evaluation_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/replay_run.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/files.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;

using test::kConfigs;

/// An evaluation of three episodes on the paper scenario whose middle log was not
/// kept: two short open-loop rollouts stand in for the policy's episodes.
struct Fixture {
  io::ScenarioFile scenario = io::load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  LoadedPolicy policy;
  Evaluation ev;

  Fixture() {
    policy.path = "runs/p/policy.auvpol";
    policy.config.env.max_steps = 321;
    policy.config_text = io::to_yaml(policy.config);
    for (std::uint64_t seed : {11u, 12u, 13u}) {
      env::AuvEnv e(policy.config.vehicle, scenario.scenario, scenario.channel, policy.config.env);
      EvaluatedEpisode ep;
      ep.seed = seed;
      ep.scenario = scenario.scenario;
      ep.buoy_names = scenario.buoy_names;
      ep.log = env::rollout(e, seed, std::vector<Vec4>(6, Vec4(25.0, 0.0, 10.0, 2.0)),
                            scenario.buoy_names)
                   .log;
      ev.episodes.push_back(std::move(ep));
    }
    ev.episodes[1].log = Table{};
  }
};

TEST(EvaluationFiles, StemHasThreeDigits) {
  EXPECT_EQ(evaluation_episode_stem(0), "episode_000");
  EXPECT_EQ(evaluation_episode_stem(42), "episode_042");
  EXPECT_EQ(evaluation_episode_stem(1234), "episode_1234");
}

TEST(EvaluationFiles, WritesEachKeptEpisodeWithItsMetadataUnderItsIndex) {
  const Fixture f;
  const std::string dir = test::fresh_test_dir("evaluation_files") + "/eval";
  const std::vector<std::string> written =
      write_evaluation_episodes(dir, f.ev, f.policy, fixed_source(f.scenario));
  ASSERT_EQ(written,
            (std::vector<std::string>{dir + "/episode_000.csv", dir + "/episode_002.csv"}));
  EXPECT_FALSE(fs::exists(dir + "/episode_001.csv"));
  EXPECT_FALSE(fs::exists(dir + "/episode_001.meta.yaml"));
  for (std::size_t i : {0u, 2u}) {
    const std::string csv = written[i == 0 ? 0 : 1];
    const Table back = io::read_csv(csv, /*allow_infinite=*/true);
    EXPECT_EQ(back.header, f.ev.episodes[i].log.header);
    EXPECT_EQ(back.rows, f.ev.episodes[i].log.rows);
    const io::EpisodeMeta m = io::load_episode_meta(io::episode_meta_path(csv));
    EXPECT_EQ(m.source, "evaluate");
    EXPECT_EQ(m.seed, f.ev.episodes[i].seed);
    EXPECT_EQ(m.max_steps, 321);
    EXPECT_FALSE(m.through_contact);
    EXPECT_EQ(m.policy, "runs/p/policy.auvpol");
    EXPECT_EQ(m.config_yaml, io::to_yaml(f.policy.config));
    EXPECT_EQ(m.scenario_yaml,
              io::to_yaml(io::ScenarioFile{"", f.scenario.scenario, f.scenario.buoy_names,
                                           f.scenario.channel, std::nullopt}));
  }
}

TEST(EvaluationFiles, AWrittenEpisodeReplaysFromItsFilesAlone) {
  const Fixture f;
  const std::string dir = test::fresh_test_dir("evaluation_files");
  const std::string csv =
      write_evaluation_episodes(dir, f.ev, f.policy, fixed_source(f.scenario)).at(0);
  const ReplayRun run = replay_recording(csv, "", 1e-9);
  const env::ReplayResult& r = run.result;
  EXPECT_TRUE(r.reproduces) << r.worst_column << " row " << r.worst_row;
  EXPECT_EQ(run.env->params().max_steps, 321);
  EXPECT_EQ(r.steps, 6);
}

// An evaluation run with another camera source than the policy's own (evaluate --cameras)
// replays as it ran: the metadata holds the config in force and, for rendered cameras, the
// scenario's water.
TEST(EvaluationFiles, AnEpisodeOnRenderedCamerasReplaysWithItsCamerasAndWater) {
  Fixture f;
  f.policy.config.env.camera_source = env::CameraSource::rendered;  // config_text says geometric
  env::ScenarioSource source = fixed_source(f.scenario);
  source.water.attenuation = Vec3(0.5, 0.2, 0.1);
  source.water.noise_sigma = 3.0;
  env::AuvEnv e(f.policy.config.vehicle, f.scenario.scenario, f.scenario.channel,
                f.policy.config.env, source.water);
  f.ev.episodes.resize(1);
  f.ev.episodes[0].log =
      env::rollout(e, 11, std::vector<Vec4>(4, Vec4(25.0, 0.0, 10.0, 2.0)), f.scenario.buoy_names)
          .log;
  const std::string dir = test::fresh_test_dir("evaluation_files") + "/rendered";
  const std::string csv = write_evaluation_episodes(dir, f.ev, f.policy, source).at(0);
  const io::EpisodeMeta m = io::load_episode_meta(io::episode_meta_path(csv));
  const io::ScenarioFile back = io::parse_scenario(m.scenario_yaml, "meta");
  ASSERT_TRUE(back.water.has_value());
  EXPECT_EQ(back.water->attenuation, source.water.attenuation);
  EXPECT_EQ(back.water->noise_sigma, 3.0);
  const ReplayRun run = replay_recording(csv, "", 1e-9);
  EXPECT_EQ(run.env->params().camera_source, env::CameraSource::rendered);
  EXPECT_TRUE(run.result.reproduces) << run.result.worst_column << " row " << run.result.worst_row;
}

TEST(EvaluationFiles, NoKeptLogStillCreatesTheFolder) {
  Fixture f;
  for (EvaluatedEpisode& ep : f.ev.episodes) ep.log = Table{};
  const std::string dir = test::fresh_test_dir("evaluation_files") + "/empty";
  EXPECT_TRUE(write_evaluation_episodes(dir, f.ev, f.policy, fixed_source(f.scenario)).empty());
  EXPECT_TRUE(fs::is_directory(dir));
}

}  // namespace
}  // namespace auvplan::runs
