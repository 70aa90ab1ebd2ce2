// A real (tiny) run: trained and evaluated once, skipped when finished,
// re-evaluated when the evaluation changes, refused when the config changed.

#include "auvplan/experiment/runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "auvplan/core/error.hpp"
#include "auvplan/io/files.hpp"
#include "support/files.hpp"

namespace auvplan::experiment {
namespace {

namespace fs = std::filesystem;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: ctest runs the tests of this file in parallel.
    out_ = test::fresh_test_dir("experiment_runner");
    exp_ =
        load_experiment(std::string(AUVPLAN_SOURCE_DIR) + "/tests/cli/data/tiny_experiment.yaml");
    exp_.train_episodes = 2;
    exp_.has_generalisation = false;
    exp_.evaluation.episodes = 1;
    exp_.seeds = {1};
    exp_.methods.resize(1);
  }
  std::string out_;
  ExperimentConfig exp_;
};

TEST_F(RunnerTest, TrainsOnceThenSkips) {
  const RunSpec run{0, 0, 1};
  EXPECT_EQ(run_state(exp_, run, out_), RunState::fresh);
  const RunOutcome first = execute_run(exp_, run, out_);
  EXPECT_EQ(first.state_before, RunState::fresh);
  EXPECT_FALSE(first.stopped);
  EXPECT_TRUE(fs::exists(result_path(first.dir)));
  EXPECT_TRUE(fs::exists(fs::path(first.dir) / "eval" / "episode_000.csv"));
  EXPECT_EQ(first.result.train_episodes, 2);
  EXPECT_EQ(run_state(exp_, run, out_), RunState::finished);

  const RunOutcome again = execute_run(exp_, run, out_);
  EXPECT_EQ(again.state_before, RunState::finished);
  EXPECT_EQ(to_json(again.result), to_json(first.result));

  // Another evaluation re-evaluates the same policy; another budget continues training.
  exp_.evaluation.episodes = 2;
  EXPECT_EQ(run_state(exp_, run, out_), RunState::partial);
  const RunOutcome reeval = execute_run(exp_, run, out_);
  EXPECT_EQ(reeval.result.train_episodes, 2);
  EXPECT_EQ(metric_value(reeval.result, "episodes"), 2.0);
  exp_.train_episodes = 3;
  EXPECT_EQ(execute_run(exp_, run, out_).result.train_episodes, 3);

  // A changed config is refused rather than mixed in.
  exp_.methods[0].overrides_yaml = "{reward: {k1: 0.5}}";
  EXPECT_THROW(run_state(exp_, run, out_), ConfigError);
  ShareSummary share = run_share(exp_, out_, 0, 1, 1, nullptr, nullptr);
  EXPECT_EQ(share.failures.size(), 1u);
  EXPECT_THROW(collect_results(exp_, out_ + "/nothing"), IoError);
}

// Runs share nothing but the summary and the callback, so two threads give every run the
// result one thread gives it, bit for bit. CI runs this under ThreadSanitizer.
TEST_F(RunnerTest, TwoThreadsGiveTheResultsOfOne) {
  exp_.seeds = {1, 2, 3};
  const std::string serial = out_ + "/serial";
  const std::string parallel = out_ + "/parallel";
  const ShareSummary one = run_share(exp_, serial, 0, 1, 1, nullptr, nullptr);
  int callbacks = 0;
  const ShareSummary two =
      run_share(exp_, parallel, 0, 1, 2, nullptr, [&](const RunOutcome&) { ++callbacks; });
  EXPECT_EQ(one.finished, 3);
  EXPECT_EQ(two.finished, 3);
  EXPECT_TRUE(two.failures.empty());
  EXPECT_EQ(callbacks, 3);
  const std::vector<RunResult> a = collect_results(exp_, serial);
  const std::vector<RunResult> b = collect_results(exp_, parallel);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    RunResult bi = b[i];
    bi.train_wall_s = a[i].train_wall_s;  // the one field that measures the machine
    EXPECT_EQ(to_json(bi), to_json(a[i])) << "run " << i;
  }
}

// A stop raised before the share starts ends it with no run begun.
TEST_F(RunnerTest, AStopRaisedBeforehandStartsNoRun) {
  exp_.seeds = {1, 2};
  const std::atomic<bool> stop{true};
  const ShareSummary sum = run_share(exp_, out_, 0, 1, 2, &stop, nullptr);
  EXPECT_EQ(sum.finished + sum.stopped, 0);
  EXPECT_TRUE(sum.failures.empty());
}

// The same config under another experiment's method name (a run copied in, as docs/results
// READMEs describe): counted as this slot's run, and reported under this slot's name.
TEST_F(RunnerTest, AFinishedRunCopiedFromAnotherMethodNameIsThisSlotsRun) {
  const RunSpec run{0, 0, 1};
  const RunOutcome first = execute_run(exp_, run, out_);
  RunResult elsewhere = first.result;
  elsewhere.method = "k3_off";
  elsewhere.scenario = "paper_sim";
  io::write_file_atomic(result_path(first.dir), to_json(elsewhere));
  const RunOutcome again = execute_run(exp_, run, out_);
  EXPECT_EQ(again.state_before, RunState::finished);
  EXPECT_EQ(again.result.method, exp_.methods[0].name);
  EXPECT_EQ(again.result.scenario, exp_.scenarios[0].name);
  EXPECT_EQ(to_json(again.result), to_json(first.result));
  // The report's results too.
  EXPECT_EQ(to_json(collect_results(exp_, out_).at(0)), to_json(first.result));
}

// A folder written by an earlier version: its config.yaml lacks keys added since (with
// defaults that keep the old behaviour) and its result.json records that version's hash.
TEST_F(RunnerTest, AFolderFromAnEarlierVersionWithTheSameConfigCountsAsFinished) {
  const RunSpec run{0, 0, 1};
  const RunOutcome first = execute_run(exp_, run, out_);
  const fs::path config = fs::path(first.dir) / "config.yaml";
  std::string text;
  {
    std::ifstream in(config);
    for (std::string line; std::getline(in, line);)
      if (line.find("target_noise") == std::string::npos) text += line + "\n";
  }
  io::write_file_atomic(config.string(), text);
  RunResult old = first.result;
  old.config_hash ^= 0x5a5a;  // what the earlier version hashed
  io::write_file_atomic(result_path(first.dir), to_json(old));
  EXPECT_EQ(run_state(exp_, run, out_), RunState::finished);
  // A real change is still refused.
  exp_.methods[0].overrides_yaml = "{reward: {k1: 0.5}}";
  EXPECT_THROW(run_state(exp_, run, out_), ConfigError);
}

}  // namespace
}  // namespace auvplan::experiment
