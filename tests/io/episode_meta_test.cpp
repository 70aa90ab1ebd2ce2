#include "auvplan/io/episode_meta.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "auvplan/io/config.hpp"
#include "auvplan/io/files.hpp"
#include "support/files.hpp"

namespace auvplan::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using test::kConfigs;

/// One folder per test: ctest -j runs the tests in parallel processes.
class EpisodeMetaFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(AUVPLAN_TEST_TMP) / "episode_meta" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    make_directories(dir_.string());
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

/// Metadata as simulate writes it: the resolved paper config (without its
/// scenario key) and scenario.
EpisodeMeta paper_meta() {
  RunConfig c = load_config(kConfigs + "/paper.yaml");
  c.scenario.clear();
  EpisodeMeta m;
  m.source = "simulate";
  m.seed = 42;
  m.max_steps = 340;
  m.through_contact = true;
  m.config_yaml = to_yaml(c);
  m.scenario_yaml = to_yaml(load_scenario(kConfigs + "/scenarios/paper_sim.yaml"));
  return m;
}

std::string meta_error(const std::string& text) {
  try {
    parse_episode_meta(text, "m.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

/// The paper metadata's text with the first `from` replaced by `to`.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = to_yaml(paper_meta());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(EpisodeMetaPath, ReplacesTheCsvExtension) {
  EXPECT_EQ(episode_meta_path("dir/ep.csv"), "dir/ep.meta.yaml");
  EXPECT_EQ(episode_meta_path("/a/b/paper_sim.csv"), "/a/b/paper_sim.meta.yaml");
  EXPECT_EQ(episode_meta_path("ep.csv"), "ep.meta.yaml");
  EXPECT_EQ(episode_meta_path("dir/ep.txt"), "dir/ep.txt.meta.yaml");
  EXPECT_EQ(episode_meta_path("dir.csv/ep"), "dir.csv/ep.meta.yaml");
  EXPECT_EQ(episode_meta_path("dir/.csv"), "dir/.csv.meta.yaml");
}

TEST_F(EpisodeMetaFiles, ResolvedConfigAndScenarioSurviveTheRoundTrip) {
  const EpisodeMeta m = paper_meta();
  write_episode_meta(path("ep.meta.yaml"), m);
  const EpisodeMeta back = load_episode_meta(path("ep.meta.yaml"));
  EXPECT_EQ(back.source, m.source);
  EXPECT_EQ(back.seed, m.seed);
  EXPECT_EQ(back.max_steps, m.max_steps);
  EXPECT_EQ(back.through_contact, m.through_contact);
  EXPECT_EQ(back.policy, m.policy);
  EXPECT_EQ(back.config_yaml, m.config_yaml);
  EXPECT_EQ(back.scenario_yaml, m.scenario_yaml);
  // Parsed again, they print the same resolved values.
  const RunConfig c = parse_config(back.config_yaml, path("ep.meta.yaml") + ":config");
  const ScenarioFile s = parse_scenario(back.scenario_yaml, path("ep.meta.yaml") + ":scenario");
  EXPECT_EQ(to_yaml(c), m.config_yaml);
  EXPECT_EQ(to_yaml(s), m.scenario_yaml);
  // The embedded config names no scenario file, so nothing depends on the meta's folder.
  EXPECT_TRUE(c.scenario_path.empty());
  EXPECT_EQ(s.buoy_names, (std::vector<std::string>{"B1", "B2", "B3"}));
  // The file shows the format and embeds the texts as literal blocks.
  std::ifstream in(path("ep.meta.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\nformat: auvplan-episode/1\n"));
  EXPECT_THAT(text.str(),
              HasSubstr("\nconfig: |\n  scenario: \"\"\n  seed: 1\n  vehicle:\n    m_u: 11.5\n"));
  EXPECT_THAT(text.str(), HasSubstr("\nscenario: |\n  name: paper_sim\n"));
  // Nothing is left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);
}

TEST(EpisodeMeta, EveryShippedFileAndTheDefaultsRoundTrip) {
  std::vector<std::string> configs = {to_yaml(RunConfig{}), paper_meta().config_yaml};
  for (const char* name : {"paper_sim", "pool_single", "pool_dense"}) {
    EpisodeMeta m = paper_meta();
    m.source = "evaluate";
    m.policy = "runs/a b/policy \"final\".bin";
    m.through_contact = false;
    m.scenario_yaml = to_yaml(load_scenario(kConfigs + "/scenarios/" + name + ".yaml"));
    m.config_yaml = configs[std::string(name) == "paper_sim" ? 1 : 0];
    const EpisodeMeta back = parse_episode_meta(to_yaml(m), "m.yaml");
    EXPECT_EQ(back.policy, m.policy) << name;
    EXPECT_EQ(back.source, "evaluate") << name;
    EXPECT_FALSE(back.through_contact) << name;
    EXPECT_EQ(to_yaml(parse_scenario(back.scenario_yaml, "m.yaml:scenario")), m.scenario_yaml)
        << name;
    EXPECT_EQ(to_yaml(parse_config(back.config_yaml, "m.yaml:config")), m.config_yaml) << name;
  }
}

TEST(EpisodeMeta, EmbeddedTextsReadBackByteForByte) {
  // Trailing newlines (none, one, several), leading blanks and indentation,
  // tabs, trailing spaces, quotes, and control characters (quoted fallback).
  const std::vector<std::string> texts = {"a: 1",
                                          "a: 1\n",
                                          "a: 1\n\n\n",
                                          "  a: 1\n  b: 2\n",
                                          "\n\n  a: 1\n",
                                          "a:\tb\n",
                                          "a: 1   \nb: 2\n",
                                          "a: \"q\" \\ 'x'\n",
                                          "a: 1\r\nb: 2\r\n",
                                          "a: |\n  x\n\n  y\n",
                                          "# comment\n",
                                          "a: 1\n   \nb: 2\n",
                                          " \n x: 1\n",
                                          "\xc3\xa9t\xc3\xa9: 1\n"};
  for (const std::string& t : texts) {
    EpisodeMeta m = paper_meta();
    m.config_yaml = t;
    m.scenario_yaml = t;
    const std::string yaml = to_yaml(m);
    EpisodeMeta back;
    ASSERT_NO_THROW(back = parse_episode_meta(yaml, "m.yaml")) << yaml;
    EXPECT_EQ(back.config_yaml, t) << yaml;
    EXPECT_EQ(back.scenario_yaml, t) << yaml;
  }
}

TEST(EpisodeMeta, BadFilesNameFileLineKeyAndExpectation) {
  EXPECT_EQ(meta_error(variant("format: auvplan-episode/1", "format: auvplan-episode/2")),
            "m.yaml:3:9: format: is 'auvplan-episode/2'; expected auvplan-episode/1 (the metadata "
            "auvplan "
            "simulate or evaluate writes beside an episode CSV)");
  // Missing keys are placed at the mapping that lacks them (line 3, after the comments).
  EXPECT_THAT(meta_error(variant("format: auvplan-episode/1\n", "")),
              HasSubstr("m.yaml:3:1: format: is missing"));
  EXPECT_THAT(meta_error(variant("seed: 42\n", "")), HasSubstr("seed: is missing"));
  EXPECT_THAT(meta_error(variant("seed: 42", "seed: -3")),
              HasSubstr("m.yaml:5:7: seed: is '-3'; expected a non-negative"));
  EXPECT_THAT(meta_error(variant("max_steps: 340", "max_steps: many")),
              HasSubstr("m.yaml:6:12: max_steps: is 'many'; expected a whole number"));
  EXPECT_THAT(meta_error(variant("max_steps: 340", "max_steps: 0")),
              HasSubstr("m.yaml:6:12: max_steps: must be >= 1, got 0"));
  EXPECT_THAT(
      meta_error(variant("source: simulate", "source: train")),
      HasSubstr("m.yaml:4:9: source: unknown value 'train'; expected one of simulate, evaluate"));
  EXPECT_THAT(meta_error(variant("through_contact: true", "through_contact: maybe")),
              HasSubstr("through_contact: is 'maybe'; expected true or false"));
  EXPECT_THAT(meta_error(variant("policy:", "polcy:")),
              HasSubstr("polcy: unknown key; did you mean 'policy'?"));
  EXPECT_THAT(meta_error(variant("config: |", "config: \"\"\nold_config: |")),
              HasSubstr("config: is empty"));
  EXPECT_THAT(meta_error("seed: [1\n"), HasSubstr("m.yaml:2:1: YAML syntax error"));
  EXPECT_THAT(meta_error("- a\n- b\n"), HasSubstr("expected a mapping"));
  // A config file passed as metadata.
  EXPECT_THAT(meta_error("vehicle:\n  m_u: 11.5\n"), HasSubstr("m.yaml:1:1: format: is missing"));
}

TEST_F(EpisodeMetaFiles, MissingFilesAndUnwritableFoldersAreReported) {
  EXPECT_THROW(load_episode_meta(path("none.meta.yaml")), ConfigError);
  EXPECT_THROW(write_episode_meta(path("no/such/dir/ep.meta.yaml"), paper_meta()), IoError);
  EpisodeMeta bad = paper_meta();
  bad.source = "train";
  EXPECT_THROW(write_episode_meta(path("bad.meta.yaml"), bad), ConfigError);
  bad = paper_meta();
  bad.max_steps = 0;
  EXPECT_THROW(to_yaml(bad), ConfigError);
  bad = paper_meta();
  bad.scenario_yaml.clear();
  EXPECT_THROW(to_yaml(bad), ConfigError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 0);
}

}  // namespace
}  // namespace auvplan::io
