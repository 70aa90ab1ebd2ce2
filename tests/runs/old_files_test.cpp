// Files written before the one-codec redesign (tests/data/format_v3, made by commit
// aa45f1d) still load: a checkpoint taken mid-episode resumes exactly as an
// uninterrupted run of this version, and a policy acts bit for bit as this version's.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "auvplan/core/rng.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/files.hpp"

namespace auvplan::runs {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/format_v3/";

class OldFiles : public ::testing::TestWithParam<const char*> {
 protected:
  io::RunConfig config() const { return io::load_config(kData + GetParam() + ".yaml"); }
  io::ScenarioFile scenario() const { return io::load_scenario(config().scenario_path); }
};

TEST_P(OldFiles, AMidEpisodeCheckpointResumesAsAnUninterruptedRun) {
  const std::string dir = test::fresh_test_dir("old_files");
  fs::copy(kData + GetParam(), dir + "/old", fs::copy_options::recursive);
  ASSERT_TRUE(
      io::read_rl_file(dir + "/old/checkpoint.ckpt", io::RlFileKind::checkpoint).header.version ==
      3);
  io::RunConfig whole = config();
  whole.train.max_env_steps = 0;  // the old run stopped at 100 steps, inside episode 3
  TrainingRun resumed(whole, scenario(), dir + "/old");
  ASSERT_EQ(resumed.run(true).result.status, rl::TrainStatus::budget_reached);
  TrainingRun straight(whole, scenario(), dir + "/new");
  ASSERT_EQ(straight.run(false).result.status, rl::TrainStatus::budget_reached);
  EXPECT_EQ(test::file_bytes(dir + "/old/policy.auvpol"),
            test::file_bytes(dir + "/new/policy.auvpol"));
  // The resumed log keeps the old run's episodes as they were written (wall times
  // included), so the second half really continued the old checkpoint.
  const std::string old_log = test::file_bytes(kData + GetParam() + "/train_log.csv");
  ASSERT_FALSE(old_log.empty());
  EXPECT_EQ(test::file_bytes(dir + "/old/train_log.csv").rfind(old_log, 0), 0u);
}

TEST_P(OldFiles, APolicyActsBitForBitAsThisVersionsOwn) {
  const std::string dir = test::fresh_test_dir("old_files");
  TrainingRun again(config(), scenario(), dir);  // the same 100-step budget
  ASSERT_EQ(again.run(false).result.status, rl::TrainStatus::budget_reached);
  LoadedPolicy old_policy = load_policy(kData + GetParam() + "/policy.auvpol");
  LoadedPolicy new_policy = load_policy(dir + "/policy.auvpol");
  EXPECT_EQ(old_policy.policy->method(), new_policy.policy->method());
  const int n = old_policy.policy->observation_size();
  ASSERT_EQ(n, new_policy.policy->observation_size());
  Rng rng(4);
  Eigen::VectorXf obs(n), a(4), b(4);
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < n; ++i) obs[i] = static_cast<float>(rng.uniform(-3.0, 3.0));
    old_policy.policy->act(obs, a);
    new_policy.policy->act(obs, b);
    ASSERT_EQ(a, b) << "observation " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, OldFiles, ::testing::Values("ddpg", "dqn", "qlearning"));

}  // namespace
}  // namespace auvplan::runs
