// Experiment files: parsing, defaults, override merging and the errors.

#include "auvplan/experiment/experiment_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan::experiment {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(AUVPLAN_SOURCE_DIR) + "/tests/cli/data/";
// Parsed as if the file were in tests/cli/data, so relative paths resolve.
const std::string kName = kDir + "inline.yaml";

const std::string kBase = R"(name: t
base_config: tiny_train.yaml
scenarios:
  - {name: paper, file: ../../../configs/scenarios/paper_sim.yaml}
)";

std::string error_of(const std::string& yaml) {
  try {
    parse_experiment(yaml, kName);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExperimentConfig, ShippedTinyExperimentParses) {
  const ExperimentConfig e = load_experiment(kDir + "tiny_experiment.yaml");
  EXPECT_EQ(e.name, "tiny");
  ASSERT_EQ(e.seeds.size(), 2u);
  EXPECT_EQ(e.seeds[0], 1u);
  EXPECT_EQ(e.seeds[1], 2u);
  EXPECT_EQ(e.train_episodes, 5);
  ASSERT_EQ(e.methods.size(), 2u);
  EXPECT_EQ(e.methods[1].label, "parallax H only");
  ASSERT_EQ(e.methods[0].paper.size(), 1u);
  EXPECT_EQ(e.methods[0].paper[0].first, "success_steps_mean");
  EXPECT_EQ(e.methods[0].paper[0].second, 285.0);
  EXPECT_TRUE(e.has_generalisation);
  EXPECT_EQ(e.evaluation.episodes, 2);
  ASSERT_EQ(e.claims.size(), 1u);
  EXPECT_TRUE(e.claims[0].lower);
}

TEST(ExperimentConfig, WhichPolicyIsMeasured) {
  EXPECT_EQ(parse_experiment(kBase + "methods: [{name: a}]\n", kName).evaluation.which,
            runs::PolicyChoice::final);
  const ExperimentConfig best =
      parse_experiment(kBase +
                           "evaluation: {which: best}\n"
                           "methods: [{name: a, overrides: {train: {eval_every_episodes: 2}}}]\n",
                       kName);
  EXPECT_EQ(best.evaluation.which, runs::PolicyChoice::best);
  // The best snapshot needs runs that validate: refused at the key, with the method named.
  const std::string no_validation =
      error_of(kBase + "evaluation: {which: best}\nmethods: [{name: a}]\n");
  EXPECT_THAT(no_validation, HasSubstr("inline.yaml:5"));
  EXPECT_THAT(no_validation, HasSubstr("evaluation.which"));
  EXPECT_THAT(no_validation, HasSubstr("method 'a'"));
  const std::string other = error_of(kBase + "evaluation: {which: newest}\nmethods: [{name: a}]\n");
  EXPECT_THAT(other, HasSubstr("evaluation.which"));
  EXPECT_THAT(other, HasSubstr("best"));
}

TEST(ExperimentConfig, DefaultsAndSeedList) {
  ExperimentConfig e = parse_experiment(kBase + "methods: [{name: a}]\n", kName);
  EXPECT_EQ(e.seeds.size(), 5u);
  EXPECT_EQ(e.evaluation.episodes, 20);
  EXPECT_FALSE(e.has_generalisation);
  EXPECT_EQ(e.methods[0].label, "a");
  e = parse_experiment(kBase + "seeds: [7, 3]\nmethods: [{name: a}]\n", kName);
  ASSERT_EQ(e.seeds.size(), 2u);
  EXPECT_EQ(e.seeds[0], 7u);
  EXPECT_EQ(e.seeds[1], 3u);
}

TEST(ExperimentConfig, SeedCountsAreBounded) {
  // 2^31 - 1 seeds would overflow the seed loop and allocate without end.
  EXPECT_THAT(error_of(kBase + "seeds: 2147483647\nmethods: [{name: a}]\n"),
              HasSubstr("seeds: must be in [1, 1000], got 2147483647"));
  std::string list = "seeds: [";
  for (int i = 0; i < 1001; ++i) list += (i ? ", " : "") + std::to_string(i);
  EXPECT_THAT(error_of(kBase + list + "]\nmethods: [{name: a}]\n"),
              HasSubstr("seeds: lists 1001 seeds; expected at most 1000"));
}

TEST(ExperimentConfig, OverridesReachTheRunConfig) {
  const ExperimentConfig e = load_experiment(kDir + "tiny_experiment.yaml");
  const io::RunConfig hv = run_config(e, e.methods[0], e.scenarios[0], 2);
  const io::RunConfig h = run_config(e, e.methods[1], e.scenarios[0], 2);
  EXPECT_EQ(hv.env.reward.avoidance, reward::AvoidanceMode::parallax_hv);
  EXPECT_EQ(h.env.reward.avoidance, reward::AvoidanceMode::parallax_h);
  // Maps merge key by key: the base's other reward keys survive; lists are replaced.
  EXPECT_EQ(h.env.reward.collision_penalty, 1000.0);
  EXPECT_EQ(h.ddpg.actor_hidden, (std::vector<int>{8, 8}));
  EXPECT_EQ(h.ddpg.critic_hidden, (std::vector<int>{16, 16}));
  EXPECT_EQ(h.seed, 2u);
  EXPECT_EQ(h.train.max_episodes, 5);
  EXPECT_EQ(h.scenario_path, e.scenarios[0].file);
  EXPECT_FALSE(h.generator.has_value());
}

TEST(ExperimentConfig, GeneratorScenarioTakesTheGeneratorWithTheMethodsHull) {
  const ExperimentConfig e = parse_experiment(R"(name: g
base_config: tiny_train.yaml
scenarios: [{name: gen, generator: ../../../configs/general.yaml}]
methods: [{name: wide, overrides: {vehicle: {hull: {size: [0.46, 2.0, 0.25]}}}}]
)",
                                              kName);
  const io::RunConfig c = run_config(e, e.methods[0], e.scenarios[0], 1);
  ASSERT_TRUE(c.generator.has_value());
  EXPECT_EQ(c.generator->params.hull.size.y(), 2.0);
  EXPECT_TRUE(c.scenario_path.empty());
}

TEST(ExperimentConfig, MergeYaml) {
  const std::string merged = io::merge_yaml("a: {b: 1, c: [1, 2]}\nd: x\n", "a: {c: [3]}\ne: 2\n");
  const std::string again = io::merge_yaml(merged, "{}");
  EXPECT_EQ(merged, again);
  EXPECT_THAT(merged, HasSubstr("b: 1"));
  EXPECT_THAT(merged, HasSubstr("d: x"));
  EXPECT_THAT(merged, HasSubstr("e: 2"));
  EXPECT_THAT(merged, ::testing::Not(HasSubstr("- 1")));
  EXPECT_THROW(io::merge_yaml("a: 1\n", "[1, 2]\n"), ConfigError);
}

TEST(ExperimentConfig, UnknownOverrideKeyNamesTheOverridesLine) {
  const std::string msg =
      error_of(kBase + "methods:\n  - name: a\n    overrides: {reward: {avoidanc: parallax_h}}\n");
  EXPECT_THAT(msg, HasSubstr("inline.yaml:7:"));
  EXPECT_THAT(msg, HasSubstr("methods[0].overrides.reward.avoidanc: unknown key"));
}

TEST(ExperimentConfig, BadOverrideValueNamesTheOverride) {
  const std::string msg =
      error_of(kBase + "methods:\n  - name: a\n    overrides: {reward: {k1: -1}}\n");
  EXPECT_THAT(msg, HasSubstr("inline.yaml:7:"));
  EXPECT_THAT(msg, HasSubstr("methods[0].overrides.reward.k1: must be >= 0"));
}

TEST(ExperimentConfig, AnErrorInAnOverrideNamesTheExperimentFileAndTheOverrideKeysLine) {
  try {
    parse_experiment(
        kBase + "methods:\n  - name: a\n    overrides:\n      reward:\n        k1: -1\n", kName);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << e.what();
    const LocatedIssue& issue = e.issues()[0];
    EXPECT_EQ(issue.file, kName);
    EXPECT_EQ(issue.line, 9);
    EXPECT_EQ(issue.path, "methods[0].overrides.reward.k1");
    EXPECT_THAT(issue.message, HasSubstr("must be >= 0"));
  }
}

TEST(ExperimentConfig, EveryProblemIsReported) {
  try {
    parse_experiment(kBase +
                         "seeds: 0\nevaluation: {episodes: 0}\nmethods:\n  - {name: a, overrides: "
                         "{reward: {k1: -1}}}\n",
                     kName);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(to_string(e.issues()[0]).substr(kName.size()),
              ":5:8: seeds: must be in [1, 1000], got 0; expected a count or a list");
    EXPECT_EQ(e.issues()[1].path, "evaluation.episodes");
    EXPECT_EQ(e.issues()[1].line, 6);
    EXPECT_EQ(e.issues()[2].path, "methods[0].overrides.reward.k1");
    EXPECT_EQ(e.issues()[2].line, 8);
  }
}

TEST(ExperimentConfig, Errors) {
  EXPECT_THAT(error_of(kBase + "methods: [{name: a}]\nseed: 3\n"),
              HasSubstr("seed: unknown key; did you mean 'seeds'?"));
  EXPECT_THAT(error_of(kBase + "methods: [{name: a}, {name: a}]\n"),
              HasSubstr("two methods are named 'a'"));
  EXPECT_THAT(error_of(kBase + "methods: [{name: 'a b'}]\n"),
              HasSubstr("methods[0].name: 'a b' is not a folder name"));
  EXPECT_THAT(error_of(kBase + "methods: []\n"), HasSubstr("methods: is empty"));
  EXPECT_THAT(error_of(kBase), HasSubstr("methods: is missing"));
  EXPECT_THAT(error_of(kBase + "seeds: 0\nmethods: [{name: a}]\n"),
              HasSubstr("seeds: must be in [1, 1000], got 0"));
  EXPECT_THAT(error_of(kBase + "seeds: [1, 1]\nmethods: [{name: a}]\n"),
              HasSubstr("repeats a seed"));
  EXPECT_THAT(error_of(kBase + "evaluation: {episodes: 0}\nmethods: [{name: a}]\n"),
              HasSubstr("evaluation.episodes: must be >= 1, got 0"));
  EXPECT_THAT(error_of(kBase + "methods: [{name: a, paper: {stepz_mean: 3}}]\n"),
              HasSubstr("methods[0].paper.stepz_mean: unknown metric; did you mean 'steps_mean'?"));
  EXPECT_THAT(
      error_of(kBase + "methods: [{name: a}]\nclaims: [{metric: steps_mean, lower: a, than: b}]\n"),
      HasSubstr("claims[0] names the method 'b'"));
  EXPECT_THAT(error_of(kBase + "methods: [{name: a}]\nclaims: [{metric: steps_mean, than: a}]\n"),
              HasSubstr("exactly one of `lower: METHOD` and `higher: METHOD`"));
  EXPECT_THAT(
      error_of(
          "name: t\nbase_config: tiny_train.yaml\nscenarios: [{name: s}]\nmethods: [{name: a}]\n"),
      HasSubstr("exactly one of `file`"));
  EXPECT_THAT(error_of("name: t\nbase_config: missing.yaml\nscenarios: [{name: s, file: "
                       "x.yaml}]\nmethods: [{name: a}]\n"),
              HasSubstr("missing.yaml"));
  EXPECT_THAT(error_of(kBase + "methods: [{name: a, overrides: [1]}]\n"),
              HasSubstr("methods[0].overrides: is a list"));
}

}  // namespace
}  // namespace auvplan::experiment

namespace auvplan::experiment {
namespace {

// Every shipped experiment loads, and each of its runs has a valid config.
class ShippedExperiment : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedExperiment, Loads) {
  const ExperimentConfig e =
      load_experiment(std::string(AUVPLAN_SOURCE_DIR) + "/configs/experiments/" + GetParam());
  EXPECT_GE(e.seeds.size(), 5u);
  for (const MethodSpec& m : e.methods) {
    for (const ScenarioSpec& s : e.scenarios) {
      EXPECT_NO_THROW(run_config(e, m, s, 1));
      // Measuring the best snapshot needs runs that keep one.
      if (e.evaluation.which == runs::PolicyChoice::best) {
        EXPECT_GT(run_config(e, m, s, 1).train.eval_every_episodes, 0) << m.name;
      }
    }
  }
}

TEST(ShippedExperiment, Fig13sBaselinesTrainTheirOwnMethodsFromTheirOwnConfigs) {
  const ExperimentConfig e =
      load_experiment(std::string(AUVPLAN_SOURCE_DIR) + "/configs/experiments/fig13_discrete.yaml");
  ASSERT_EQ(e.methods.size(), 3u);
  const std::vector<rl::Method> want = {rl::Method::ddpg, rl::Method::dqn, rl::Method::qlearning};
  for (std::size_t i = 0; i < 3; ++i) {
    const io::RunConfig c = run_config(e, e.methods[i], e.scenarios[0], 3);
    EXPECT_EQ(c.method, want[i]) << e.methods[i].name;
    EXPECT_EQ(c.seed, 3u);
    EXPECT_EQ(c.env.reward.collision_penalty, 1000.0) << "the same reward for every learner";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Configs, ShippedExperiment,
    ::testing::Values("fig09_main.yaml", "fig09_literal.yaml", "fig09_no_shaping.yaml",
                      "fig10_sensors.yaml", "fig11_columns.yaml", "fig12_weights.yaml",
                      "fig13_discrete.yaml", "fig14_pool_sparse.yaml", "fig15_pool_sparse_snr.yaml",
                      "fig17_pool_dense.yaml", "fig18_pool_dense_snr.yaml", "generalisation.yaml",
                      "disk_model.yaml", "reward_terms.yaml", "comm_term.yaml"),
    [](const auto& p) { return p.param.substr(0, p.param.find('.')); });

}  // namespace
}  // namespace auvplan::experiment
