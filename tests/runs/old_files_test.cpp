// Files written before the one-codec redesign (tests/data/format_v3, made by commit
// aa45f1d) still load: a policy file reads and writes back byte for byte, and a checkpoint
// taken mid-episode resumes and ends where an uninterrupted run of this version does.
// Training is bit-reproducible only within one build (compiler flags change rounding:
// the sanitizer build differs from Release in the 6th digit), so the runs are compared
// through their policies' actions with a tolerance; the file formats exactly.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>

#include "auvplan/core/rng.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/rl/ddpg_policy.hpp"
#include "auvplan/rl/discrete_policy.hpp"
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

// The networks of two policies of one method: their parameters, none for a table.
const nn::Mlp* network_of(const rl::Policy& p) {
  if (const auto* d = dynamic_cast<const rl::DdpgPolicy*>(&p)) return &d->actor();
  if (const auto* q = dynamic_cast<const rl::DqnPolicy*>(&p)) return &q->network();
  return nullptr;
}

// Two policies agree: their networks' parameters within `rel` of the largest, or (a table,
// whose updates are exact sums) every greedy action on random observations.
void expect_same_policy(rl::Policy& a, rl::Policy& b, float rel) {
  ASSERT_EQ(a.method(), b.method());
  const nn::Mlp* na = network_of(a);
  const nn::Mlp* nb = network_of(b);
  if (na != nullptr && nb != nullptr) {
    ASSERT_EQ(na->num_parameters(), nb->num_parameters());
    const float scale = na->parameters().cwiseAbs().maxCoeff();
    EXPECT_LE((na->parameters() - nb->parameters()).cwiseAbs().maxCoeff(), rel * scale);
    return;
  }
  const int n = a.observation_size();
  ASSERT_EQ(n, b.observation_size());
  Rng rng(4);
  Eigen::VectorXf obs(n), ua(4), ub(4);
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < n; ++i) obs[i] = static_cast<float>(rng.uniform(-3.0, 3.0));
    a.act(obs, ua);
    b.act(obs, ub);
    ASSERT_EQ(ua, ub) << "observation " << k;
  }
}

// Float rounding of the networks, amplified by a few dozen gradient steps; a broken resume
// (another episode, other data in the pool) moves parameters by far more.
constexpr float kAcrossBuilds = 1e-3f;

TEST_P(OldFiles, AMidEpisodeCheckpointResumesAsAnUninterruptedRun) {
  const std::string dir = test::fresh_test_dir("old_files");
  fs::copy(kData + GetParam(), dir + "/old", fs::copy_options::recursive);
  ASSERT_EQ(
      io::read_rl_file(dir + "/old/checkpoint.ckpt", io::RlFileKind::checkpoint).header.version,
      3u);
  io::RunConfig whole = config();
  whole.train.max_env_steps = 0;  // the old run stopped at 100 steps, inside episode 3
  TrainingRun resumed(whole, scenario(), dir + "/old");
  ASSERT_EQ(resumed.run(true).result.status, rl::TrainStatus::budget_reached);
  TrainingRun straight(whole, scenario(), dir + "/new");
  ASSERT_EQ(straight.run(false).result.status, rl::TrainStatus::budget_reached);
  LoadedPolicy a = load_policy(dir + "/old/policy.auvpol");
  LoadedPolicy b = load_policy(dir + "/new/policy.auvpol");
  expect_same_policy(*a.policy, *b.policy, kAcrossBuilds);
  // The resumed log keeps the old run's episodes as they were written (wall times
  // included), so the second half really continued the old checkpoint. The old log
  // predates the validation columns; they come back NaN.
  const Table old_log = io::read_csv(kData + GetParam() + "/train_log.csv", true, true);
  const Table new_log = io::read_csv(dir + "/old/train_log.csv", true, true);
  ASSERT_FALSE(old_log.rows.empty());
  ASSERT_EQ(new_log.header, train_log_header());
  ASSERT_GE(new_log.rows.size(), old_log.rows.size());
  for (std::size_t i = 0; i < old_log.rows.size(); ++i) {
    const std::vector<double>& was = old_log.rows[i];
    const std::vector<double>& is = new_log.rows[i];
    ASSERT_EQ(was.size() + 2, is.size());
    for (std::size_t j = 0; j < was.size(); ++j)
      EXPECT_TRUE(was[j] == is[j] || (std::isnan(was[j]) && std::isnan(is[j])))
          << "row " << i << " column " << old_log.header[j];
    EXPECT_TRUE(std::isnan(is[was.size()]));
  }
}

TEST_P(OldFiles, APolicyFileReadsAndWritesBackByteForByte) {
  const std::string path = kData + GetParam() + "/policy.auvpol";
  const io::RlFile file = io::read_rl_file(path, io::RlFileKind::policy);
  const std::unique_ptr<rl::Policy> policy = io::decode_policy(file, path);
  const std::string again = test::fresh_test_dir("old_files") + "/again.auvpol";
  io::save_policy_file(again, *policy, file.header.obs_preset, file.header.config_hash,
                       file.header.config_text);
  EXPECT_EQ(test::file_bytes(again), test::file_bytes(path));
}

TEST_P(OldFiles, APolicyActsAsThisVersionsOwn) {
  const std::string dir = test::fresh_test_dir("old_files");
  TrainingRun again(config(), scenario(), dir);  // the same 100-step budget
  ASSERT_EQ(again.run(false).result.status, rl::TrainStatus::budget_reached);
  LoadedPolicy old_policy = load_policy(kData + GetParam() + "/policy.auvpol");
  LoadedPolicy new_policy = load_policy(dir + "/policy.auvpol");
  EXPECT_EQ(old_policy.policy->method(), new_policy.policy->method());
  expect_same_policy(*old_policy.policy, *new_policy.policy, kAcrossBuilds);
}

INSTANTIATE_TEST_SUITE_P(Methods, OldFiles, ::testing::Values("ddpg", "dqn", "qlearning"));

}  // namespace
}  // namespace auvplan::runs
