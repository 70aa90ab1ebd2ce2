#include "auvplan/runs/training_run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "auvplan/io/files.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "support/files.hpp"
#include "support/paper.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::kConfigs;

std::string training_run_dir() { return test::fresh_test_dir("training_run"); }

/// The paper config with tiny networks and a budget of a few short episodes, so the
/// whole run takes well under a second.
io::RunConfig small_config() {
  io::RunConfig c = io::load_config(kConfigs + "/paper.yaml");
  c.ddpg.actor_hidden = {16, 16};
  c.ddpg.critic_hidden = {16, 16};
  c.ddpg.batch_size = 16;
  c.ddpg.warmup_episodes = 1;
  c.ddpg.update_every = 5;
  c.ddpg.gradient_steps = 5;
  c.train.max_episodes = 4;
  c.env.max_steps = 40;
  c.train.checkpoint_every_episodes = 0;
  c.env.surface.sphere_n_lat = 4;  // few surface points: this test checks bookkeeping, not sensing
  c.env.surface.sphere_n_lon = 6;
  c.env.surface.column_n_theta = 6;
  c.env.surface.column_n_z = 2;
  c.env.surface.column_cap_rings = 0;
  return c;
}

using test::paper_scenario;

TEST(TrainingRun, WritesTheRunFolderAndOneLogRowPerEpisode) {
  const std::string dir = training_run_dir() + "/run";
  TrainingRun run(small_config(), paper_scenario(), dir);
  int progress_calls = 0;
  run.set_progress_callback([&](const TrainProgress& p) {
    ++progress_calls;
    EXPECT_GE(p.success_rate, 0.0);
    EXPECT_LE(p.success_rate, 1.0);
  });
  const TrainOutcome out = run.run(false);
  EXPECT_EQ(out.result.status, rl::TrainStatus::budget_reached);
  EXPECT_TRUE(out.policy_written);
  EXPECT_EQ(progress_calls, 4);
  for (const std::string& f : {out.paths.config, out.paths.scenario, out.paths.log,
                               out.paths.checkpoint, out.paths.policy, out.paths.curve})
    EXPECT_TRUE(fs::exists(f)) << f;
  const Table log = io::read_csv(out.paths.log, true, true);
  EXPECT_EQ(log.header, train_log_header());
  ASSERT_EQ(log.rows.size(), 4u);
  const int ret = log.column("return"), track = log.column("reward_track"),
            avoid = log.column("reward_avoid"), comm = log.column("reward_comm"),
            term = log.column("reward_terminal"), steps = log.column("steps");
  for (const auto& r : log.rows) {
    // The terms of (20) add up to the return the trainer saw.
    EXPECT_NEAR(r[ret], r[track] + r[avoid] + r[comm] + r[term], 1e-9 * std::abs(r[ret]) + 1e-9);
    EXPECT_GE(r[steps], 1);
    EXPECT_LE(r[steps], 40);
  }
  // The saved config is a config: it loads and names the copied scenario.
  const io::RunConfig again = io::load_config(out.paths.config);
  EXPECT_EQ(again.scenario, "scenario.yaml");
  EXPECT_EQ(again.ddpg.actor_hidden, std::vector<int>({16, 16}));
  // A fresh run refuses to overwrite it.
  TrainingRun second(small_config(), paper_scenario(), dir);
  try {
    second.run(false);
    FAIL() << "expected a refusal";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds a training run already"));
  }
}

TEST(TrainingRun, InterruptedAndResumedEqualsUninterruptedBitForBit) {
  const std::string base = training_run_dir();
  TrainingRun straight(small_config(), paper_scenario(), base + "/straight");
  ASSERT_EQ(straight.run(false).result.status, rl::TrainStatus::budget_reached);

  // Stop in the middle of the third episode (the flag is read before every step).
  std::atomic<bool> stop{false};
  {
    TrainingRun first(small_config(), paper_scenario(), base + "/resumed");
    first.set_progress_callback([&](const TrainProgress& p) {
      if (p.stats.episode == 1) stop = true;
    });
    const TrainOutcome out = first.run(false, &stop);
    ASSERT_EQ(out.result.status, rl::TrainStatus::stopped);
    EXPECT_TRUE(out.checkpoint_written);
    EXPECT_FALSE(fs::exists(out.paths.policy));
  }
  TrainingRun second(small_config(), paper_scenario(), base + "/resumed");
  ASSERT_EQ(second.run(true).result.status, rl::TrainStatus::budget_reached);

  EXPECT_EQ(test::file_bytes(base + "/resumed/policy.auvpol"),
            test::file_bytes(base + "/straight/policy.auvpol"));
  const Table a = io::read_csv(base + "/straight/train_log.csv", true, true);
  const Table b = io::read_csv(base + "/resumed/train_log.csv", true, true);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const int wall = a.column("wall_s");
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (std::size_t j = 0; j < a.header.size(); ++j) {
      if (static_cast<int>(j) == wall || (std::isnan(a.rows[i][j]) && std::isnan(b.rows[i][j])))
        continue;
      EXPECT_EQ(a.rows[i][j], b.rows[i][j]) << "row " << i << " column " << a.header[j];
    }
  }
}

TEST(TrainingRun, ALargerBudgetExtendsAFinishedRunExactly) {
  const std::string base = training_run_dir();
  TrainingRun straight(small_config(), paper_scenario(), base + "/straight");
  straight.run(false);
  io::RunConfig shorter = small_config();
  shorter.train.max_episodes = 2;
  TrainingRun first(shorter, paper_scenario(), base + "/extended");
  ASSERT_EQ(first.run(false).result.status, rl::TrainStatus::budget_reached);
  TrainingRun second(small_config(), paper_scenario(), base + "/extended");
  const TrainOutcome out = second.run(true);
  EXPECT_EQ(out.result.episodes, 4);
  EXPECT_EQ(test::file_bytes(base + "/extended/policy.auvpol"),
            test::file_bytes(base + "/straight/policy.auvpol"));
}

TEST(TrainingRun, ResumeRefusesAnotherConfig) {
  const std::string dir = training_run_dir() + "/run";
  TrainingRun run(small_config(), paper_scenario(), dir);
  run.run(false);
  io::RunConfig other = small_config();
  other.ddpg.gamma = 0.95;
  TrainingRun resumed(other, paper_scenario(), dir);
  try {
    resumed.run(true);
    FAIL() << "expected a refusal";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("written with another config"));
  }
}

TEST(TrainingRun, ResumeRefusesACheckpointCopiedFromAnotherRun) {
  const std::string base = training_run_dir();
  io::RunConfig other = small_config();
  other.ddpg.gamma = 0.95;
  TrainingRun(other, paper_scenario(), base + "/other").run(false);
  TrainingRun(small_config(), paper_scenario(), base + "/mine").run(false);
  fs::copy_file(base + "/other/checkpoint.ckpt", base + "/mine/checkpoint.ckpt",
                fs::copy_options::overwrite_existing);
  const std::string before = test::file_bytes(base + "/mine/train_log.csv");
  TrainingRun resumed(small_config(), paper_scenario(), base + "/mine");
  try {
    resumed.run(true);
    FAIL() << "expected a refusal";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("checkpoint.ckpt: a checkpoint of another config"));
  }
  EXPECT_EQ(test::file_bytes(base + "/mine/train_log.csv"), before) << "nothing written";
}

TEST(TrainingRun, ASecondRunOnAHeldFolderIsRefusedWithTheHoldersPid) {
  const std::string dir = training_run_dir() + "/run";
  {
    const io::FolderLock held(dir);
    TrainingRun run(small_config(), paper_scenario(), dir);
    try {
      run.run(false);
      FAIL() << "expected a refusal";
    } catch (const IoError& e) {
      EXPECT_THAT(e.what(), HasSubstr("in use by process " + std::to_string(::getpid())));
    }
    EXPECT_FALSE(fs::exists(dir + "/config.yaml")) << "nothing written";
  }
  TrainingRun after(small_config(), paper_scenario(), dir);
  EXPECT_EQ(after.run(false).result.status, rl::TrainStatus::budget_reached) << "lock released";
}

TEST(TrainingRun, TemporariesOfAKilledWriterAreRemovedOnTheNextStart) {
  const std::string dir = training_run_dir() + "/run";
  fs::create_directories(dir + "/eval");
  for (const char* f :
       {"/checkpoint.ckpt.tmp.4242", "/eval/episodes.csv.tmp.7", "/notes.tmp.txt", "/eval/.tmp.5"})
    std::ofstream(dir + f) << "x";
  TrainingRun(small_config(), paper_scenario(), dir).run(false);
  EXPECT_FALSE(fs::exists(dir + "/checkpoint.ckpt.tmp.4242"));
  EXPECT_FALSE(fs::exists(dir + "/eval/episodes.csv.tmp.7"));
  EXPECT_TRUE(fs::exists(dir + "/notes.tmp.txt")) << "not an AtomicFile temporary";
  EXPECT_TRUE(fs::exists(dir + "/eval/.tmp.5")) << "no target name";
}

TEST(TrainingRun, ResumesAFolderWhoseConfigLacksKeysAddedSinceWithTheirDefaults) {
  const std::string base = training_run_dir();
  TrainingRun straight(small_config(), paper_scenario(), base + "/straight");
  straight.run(false);
  io::RunConfig shorter = small_config();
  shorter.train.max_episodes = 2;
  TrainingRun(shorter, paper_scenario(), base + "/old").run(false);
  // As an earlier version wrote it: without the target-smoothing keys.
  const std::string config = base + "/old/config.yaml";
  std::string text;
  {
    std::ifstream in(config);
    for (std::string line; std::getline(in, line);)
      if (line.find("target_noise") == std::string::npos) text += line + "\n";
  }
  io::write_file_atomic(config, text);
  // ... and its checkpoint's header holds the hash of that version's text.
  const std::string ckpt = base + "/old/checkpoint.ckpt";
  io::RlFile file = io::read_rl_file(ckpt, io::RlFileKind::checkpoint);
  file.header.config_hash ^= 0x5a5a;
  io::write_file_atomic(ckpt, io::encode_rl_file(file.header, file.payload));
  TrainingRun resumed(small_config(), paper_scenario(), base + "/old");
  ASSERT_EQ(resumed.run(true).result.status, rl::TrainStatus::budget_reached);
  EXPECT_EQ(test::file_bytes(base + "/old/policy.auvpol"),
            test::file_bytes(base + "/straight/policy.auvpol"));
}

TEST(Evaluation, IsDeterministicAndItsMetricsMatchItsLog) {
  const std::string dir = training_run_dir() + "/run";
  TrainingRun run(small_config(), paper_scenario(), dir);
  run.run(false);
  LoadedPolicy policy = load_policy(dir + "/policy.auvpol");
  EXPECT_EQ(policy.config.ddpg.actor_hidden, std::vector<int>({16, 16}));
  const env::ScenarioSource source = fixed_source(*paper_scenario());
  const Evaluation a = evaluate_policy(policy, source, 2, 9, 2);
  const Evaluation b = evaluate_policy(policy, source, 2, 9, 2);
  ASSERT_EQ(a.episodes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.episodes[i].seed, b.episodes[i].seed);
    EXPECT_EQ(a.episodes[i].log.rows, b.episodes[i].log.rows);
    const auto& m = a.episodes[i].metrics;
    EXPECT_EQ(m.steps + 1, static_cast<int>(a.episodes[i].log.rows.size()));
    // The actor's outputs are logged in [-1, 1] and map to the commanded wrench.
    const Table& log = a.episodes[i].log;
    const int u = log.column("actor_u"), tu = log.column("tau_cmd_u");
    ASSERT_GE(u, 0);
    for (std::size_t k = 1; k < log.rows.size(); ++k) {
      EXPECT_LE(std::abs(log.rows[k][u]), 1.0);
      EXPECT_NEAR(log.rows[k][tu], 80.0 * log.rows[k][u], 1e-4);
    }
  }
  EXPECT_NE(a.episodes[0].seed, a.episodes[1].seed);
}

TEST(Evaluation, GeneratedScenariosDifferPerEpisodeAndRepeatPerSeed) {
  const std::string dir = training_run_dir() + "/run";
  io::RunConfig c = small_config();
  c.env.observation = env::ObservationPreset::general;
  c.generator.emplace();
  c.generator->params.hull = c.vehicle.hull;
  TrainingRun run(c, std::nullopt, dir);
  run.run(false);
  EXPECT_FALSE(fs::exists(dir + "/scenario.yaml"));
  LoadedPolicy policy = load_policy(dir + "/policy.auvpol");
  const env::ScenarioSource source = generated_source(*c.generator);
  const Evaluation a = evaluate_policy(policy, source, 3, 4, 0);
  const Evaluation b = evaluate_policy(policy, source, 3, 4, 0);
  EXPECT_TRUE(a.episodes[0].log.rows.empty());  // keep_logs = 0
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.episodes[i].scenario.start.eta, b.episodes[i].scenario.start.eta);
    EXPECT_EQ(a.episodes[i].metrics.steps, b.episodes[i].metrics.steps);
  }
  EXPECT_NE(a.episodes[0].scenario.start.eta, a.episodes[1].scenario.start.eta);
  EXPECT_EQ(a.aggregate.episodes, 3);
}

}  // namespace
}  // namespace auvplan::runs
