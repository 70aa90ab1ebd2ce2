#include "auvplan/io/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "auvplan/io/files.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "support/files.hpp"

namespace auvplan::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using test::kConfigs;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string paper_scenario_text() { return read_file(kConfigs + "/scenarios/paper_sim.yaml"); }

/// Replaces the first occurrence of `from` in the paper scenario and returns the error line.
std::string scenario_error(const std::string& from, const std::string& to) {
  std::string text = paper_scenario_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    parse_scenario(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string config_error(const std::string& text) {
  try {
    parse_config(text, "c.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigBounds, EverySizeHasAnUpperBoundNamedInItsMessage) {
  // Each of these allocated or looped without end before it was checked.
  EXPECT_THAT(config_error("survey:\n  points_per_buoy: 40000\n"),
              HasSubstr("survey.points_per_buoy: must be in [2, 2000]"));
  EXPECT_THAT(config_error("ddpg:\n  replay_capacity: 100000000000\n"),
              HasSubstr("ddpg.replay_capacity: must be in [1, 10000000], got 100000000000"));
  EXPECT_THAT(config_error("ddpg:\n  batch_size: 1000000\n"),
              HasSubstr("ddpg.batch_size: must be in [1, 65536], got 1000000"));
  EXPECT_THAT(config_error("ddpg:\n  critic_hidden: [100000, 100000]\n"),
              HasSubstr("ddpg.critic_hidden[1]: layers of 100000 and 100000 units make "
                        "10000000000 weights, more than 2^26"));
  EXPECT_THAT(config_error("surface_grid:\n  sphere_n_lon: 100000\n"),
              HasSubstr("surface_grid.sphere_n_lon: must be <= 1000, got 100000"));
  EXPECT_THAT(config_error("surface_grid:\n  sphere_n_lat: 1000\n  sphere_n_lon: 1000\n"),
              HasSubstr("more than 100000 points per obstacle"));
  EXPECT_THAT(config_error("method: dqn\ndqn:\n  replay_capacity: 20000000\n"),
              HasSubstr("dqn.replay_capacity: must be in [1, 10000000]"));
  rl::QLearningParams q;
  q.bins = {2};
  q.low = {0};
  q.high = {1};
  q.max_states = 30'000'000;
  EXPECT_THAT(format_issues(rl::validate(q, "qlearning")),
              HasSubstr("qlearning.max_states: must be in [1, 20000000]"));
  q.max_states = 20'000'000;
  q.action_levels = {9, 9, 9, 9};  // 6561 actions: the table could grow to 500 GB
  EXPECT_THAT(format_issues(rl::validate(q, "qlearning")),
              HasSubstr("qlearning.max_states: x 6561 actions is 131220000000 values"));
}

TEST(PaperScenario, LoadsThePapersNumbers) {
  const ScenarioFile f = load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  const auto& s = f.scenario;
  EXPECT_EQ(s.start.eta, Vec4(0, 0, -3, 0));
  EXPECT_EQ(s.target.position, Vec3(10, 9.5, -1));
  ASSERT_EQ(s.buoys.size(), 3u);
  EXPECT_EQ(s.buoys[1], Vec3(4, 7.5, 0));
  EXPECT_EQ(f.buoy_names[2], "B3");
  ASSERT_EQ(s.obstacles.size(), 7u);
  EXPECT_EQ(s.obstacles[1].name, "S2");
  EXPECT_EQ(s.obstacles[1].shape.center, Vec3(8, 3, -0.3));
  EXPECT_DOUBLE_EQ(s.obstacles[1].shape.radius, 1.2);
  // Columns stand on the floor: C2 = [3, 0.5, 0.7, 2.7].
  const auto& c2 = s.obstacles[3].shape;
  EXPECT_EQ(c2.kind, ShapeKind::column);
  EXPECT_EQ(c2.center, Vec3(3, 0.5, -4));
  EXPECT_DOUBLE_EQ(c2.radius, 0.7);
  EXPECT_DOUBLE_EQ(c2.height, 2.7);
  // It agrees with the library's own copy of the paper scenario.
  const world::ScenarioParams ref = world::paper_scenario();
  ASSERT_EQ(ref.obstacles.size(), s.obstacles.size());
  for (std::size_t i = 0; i < ref.obstacles.size(); ++i) {
    EXPECT_EQ(ref.obstacles[i].shape.center, s.obstacles[i].shape.center) << i;
    EXPECT_EQ(ref.obstacles[i].shape.radius, s.obstacles[i].shape.radius) << i;
    EXPECT_EQ(ref.obstacles[i].shape.height, s.obstacles[i].shape.height) << i;
  }
}

// README's scenario example is paper_sim.yaml with some of its buoys and obstacles left out:
// every value it shows must be the shipped file's.
TEST(PaperScenario, TheReadmeExampleShowsTheShippedFilesValues) {
  const std::string readme = read_file(std::string(AUVPLAN_SOURCE_DIR) + "/README.md");
  const std::size_t section = readme.find("## Scenario files");
  ASSERT_NE(section, std::string::npos);
  const std::size_t open = readme.find("```yaml\n", section);
  ASSERT_NE(open, std::string::npos);
  const std::size_t from = open + 8, close = readme.find("```", from);
  ASSERT_NE(close, std::string::npos);
  ScenarioFile example = parse_scenario(readme.substr(from, close - from), "README.md");
  const ScenarioFile shipped = load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  ASSERT_FALSE(example.scenario.buoys.empty());
  for (std::size_t i = 0; i < example.scenario.buoys.size(); ++i) {
    const auto it =
        std::find(shipped.buoy_names.begin(), shipped.buoy_names.end(), example.buoy_names[i]);
    ASSERT_NE(it, shipped.buoy_names.end()) << example.buoy_names[i];
    EXPECT_EQ(example.scenario.buoys[i],
              shipped.scenario.buoys[static_cast<std::size_t>(it - shipped.buoy_names.begin())]);
  }
  ASSERT_FALSE(example.scenario.obstacles.empty());
  for (const world::Obstacle& o : example.scenario.obstacles) {
    const auto it =
        std::find_if(shipped.scenario.obstacles.begin(), shipped.scenario.obstacles.end(),
                     [&](const world::Obstacle& s) { return s.name == o.name; });
    ASSERT_NE(it, shipped.scenario.obstacles.end()) << o.name;
    EXPECT_EQ(o.shape.kind, it->shape.kind) << o.name;
    EXPECT_EQ(o.shape.center, it->shape.center) << o.name;
    EXPECT_EQ(o.shape.radius, it->shape.radius) << o.name;
    EXPECT_EQ(o.shape.height, it->shape.height) << o.name;
  }
  // With the lists and the free text made the shipped file's, the rest must match exactly.
  example.scenario.buoys = shipped.scenario.buoys;
  example.buoy_names = shipped.buoy_names;
  example.scenario.obstacles = shipped.scenario.obstacles;
  example.scenario.description = shipped.scenario.description;
  EXPECT_EQ(to_yaml(example), to_yaml(shipped));
}

TEST(ScenarioErrors, EachClassNamesFileLineKeyAndExpectation) {
  EXPECT_EQ(scenario_error("tolerance: 0.5", "tolerence: 0.5"),
            "s.yaml:15:3: target.tolerence: unknown key; did you mean 'tolerance'?");
  EXPECT_EQ(scenario_error("radius: 1.2}", "radius: -1.2}"),
            "s.yaml:32:60: obstacles[1].radius: must be > 0, got -1.2");
  EXPECT_THAT(scenario_error("position: [10, 9.5, -1]", "position: [10, 9.5]"),
              HasSubstr("s.yaml:14:13: target.position: has 2 numbers; expected a list of 3"));
  EXPECT_THAT(scenario_error("position: [10, 9.5, -1]", "position: [20, 9.5, -1]"),
              HasSubstr("target.position"));
  EXPECT_THAT(scenario_error("position: [10, 9.5, -1]", "position: [20, 9.5, -1]"),
              HasSubstr("bounds"));
  EXPECT_THAT(scenario_error("center: [3, 7, -1.3], radius: 1}", "center: [0, 0, -3], radius: 1}"),
              HasSubstr("contains the start"));
  EXPECT_EQ(scenario_error("type: sphere, center: [3", "type: sphear, center: [3"),
            "s.yaml:31:22: obstacles[0].type: unknown value 'sphear'; expected one of sphere, "
            "column (did you mean 'sphere'?)");
  EXPECT_EQ(scenario_error("floor_z: -4 ", "floor_z: deep "),
            "s.yaml:17:10: floor_z: is 'deep'; expected a number");
  EXPECT_EQ(scenario_error("sensing_range: 5 ", "sensing_range: .nan "),
            "s.yaml:22:16: sensing_range: is '.nan'; expected a finite number");
  EXPECT_EQ(
      scenario_error("target:\n  position: [10, 9.5, -1]", "goal:\n  position: [10, 9.5, -1]"),
      "s.yaml:4:1: target: is missing; it is required here");
}

// The optional `water` section (perception/render.hpp): absent, it stays absent (and the
// shipped scenarios' text, embedded in every run, is unchanged); present, it is read, checked at
// its keys and written back.
TEST(ScenarioWater, IsOptionalReadCheckedAndWrittenBack) {
  const ScenarioFile plain = parse_scenario(paper_scenario_text(), "s.yaml");
  EXPECT_FALSE(plain.water.has_value());
  EXPECT_EQ(to_yaml(plain).find("water"), std::string::npos);

  const std::string with_water =
      paper_scenario_text() + "\nwater: {attenuation: [0.5, 0.2, 0.1], noise_sigma: 0}\n";
  const ScenarioFile w = parse_scenario(with_water, "s.yaml");
  ASSERT_TRUE(w.water.has_value());
  EXPECT_EQ(w.water->attenuation, Vec3(0.5, 0.2, 0.1));
  EXPECT_EQ(w.water->noise_sigma, 0.0);
  EXPECT_EQ(w.water->ambient, perception::WaterParams{}.ambient);
  const ScenarioFile back = parse_scenario(to_yaml(w), "back.yaml");
  ASSERT_TRUE(back.water.has_value());
  EXPECT_EQ(back.water->attenuation, w.water->attenuation);

  EXPECT_THAT(scenario_error("floor_z: -4 ", "water: {attenuation: [-1, 0, 0]}\nfloor_z: -4 "),
              HasSubstr("water.attenuation[0]: must be in [0, 10], got -1"));
  EXPECT_THAT(scenario_error("floor_z: -4 ", "water: {haze: 1}\nfloor_z: -4 "),
              HasSubstr("water.haze: unknown key"));
}

// cameras.source picks the parallax's origin; it round-trips, and a typo is one line.
TEST(Config, CameraSourceIsReadWrittenAndChecked) {
  EXPECT_EQ(parse_config("seed: 1\n", "c.yaml").env.camera_source, env::CameraSource::geometric);
  const RunConfig c = parse_config("cameras:\n  source: rendered\n", "c.yaml");
  EXPECT_EQ(c.env.camera_source, env::CameraSource::rendered);
  EXPECT_EQ(parse_config(to_yaml(c), "round.yaml").env.camera_source, env::CameraSource::rendered);
  EXPECT_EQ(config_error("cameras:\n  source: pictures\n"),
            "c.yaml:2:11: cameras.source: unknown value 'pictures'; expected one of geometric, "
            "rendered");
}

// cameras.parallax_model and cameras.shape_fit reach the rendered source; they round-trip,
// and a typo or a bad value is one line naming it.
TEST(Config, ParallaxModelIsReadWrittenAndChecked) {
  EXPECT_EQ(parse_config("seed: 1\n", "c.yaml").env.parallax_model,
            perception::ParallaxModel::points);
  const RunConfig c = parse_config(
      "cameras:\n  parallax_model: shapes\n  shape_fit: {sphere_residual_px: 1.5, min_edges: 20, "
      "min_overlap: 0.8}\n",
      "c.yaml");
  EXPECT_EQ(c.env.parallax_model, perception::ParallaxModel::shapes);
  EXPECT_EQ(c.env.shape_fit.sphere_residual_px, 1.5);
  EXPECT_EQ(c.env.shape_fit.min_edges, 20);
  const RunConfig round = parse_config(to_yaml(c), "round.yaml");
  EXPECT_EQ(round.env.parallax_model, perception::ParallaxModel::shapes);
  EXPECT_EQ(round.env.shape_fit.min_edges, 20);
  EXPECT_EQ(round.env.shape_fit.min_overlap, 0.8);
  EXPECT_EQ(config_error("cameras:\n  parallax_model: blobs\n"),
            "c.yaml:2:19: cameras.parallax_model: unknown value 'blobs'; expected one of points, "
            "shapes");
  EXPECT_EQ(config_error("cameras:\n  shape_fit: {min_edges: 2}\n"),
            "c.yaml:2:26: cameras.shape_fit.min_edges: must be in [3, 1e+06], got 2");
  EXPECT_EQ(config_error("cameras:\n  shape_fit: {min_overlap: 1.5}\n"),
            "c.yaml:2:28: cameras.shape_fit.min_overlap: must be in [0, 1], got 1.5");
}

// cameras.detector and cameras.match reach the environment's rendered source; they
// round-trip, and a bad value or key is one line naming it.
TEST(Config, CameraDetectorIsReadWrittenAndChecked) {
  const RunConfig d = parse_config("seed: 1\n", "c.yaml");
  EXPECT_EQ(d.env.detector.edge_contrast, perception::DetectorParams{}.edge_contrast);
  const RunConfig c = parse_config(
      "cameras:\n  detector: {edge_contrast: 8, min_area_px: 80, min_contrast: 9, noise_factor: "
      "4, neck_depth_px: 7}\n  match: {epipolar_tolerance_px: 6}\n",
      "c.yaml");
  EXPECT_EQ(c.env.detector.edge_contrast, 8.0);
  EXPECT_EQ(c.env.detector.min_area_px, 80);
  EXPECT_EQ(c.env.detector.min_contrast, 9.0);
  EXPECT_EQ(c.env.detector.noise_factor, 4.0);
  EXPECT_EQ(c.env.detector.neck_depth_px, 7.0);
  EXPECT_EQ(c.env.match.epipolar_tolerance_px, 6.0);
  EXPECT_TRUE(c.env.match.rectified);
  const RunConfig round = parse_config(to_yaml(c), "round.yaml");
  EXPECT_EQ(round.env.detector.min_area_px, 80);
  EXPECT_EQ(round.env.detector.neck_depth_px, 7.0);
  EXPECT_EQ(round.env.match.epipolar_tolerance_px, 6.0);
  EXPECT_EQ(d.env.camera_threads, 1);
  EXPECT_EQ(parse_config(to_yaml(parse_config("cameras: {threads: 2}\n", "c.yaml")), "r.yaml")
                .env.camera_threads,
            2);
  EXPECT_EQ(config_error("cameras: {threads: 3}\n"),
            "c.yaml:1:20: cameras.threads: must be 1 or 2 (one thread per stereo pair), got 3");
  EXPECT_EQ(config_error("cameras:\n  detector: {min_area_px: 0}\n"),
            "c.yaml:2:27: cameras.detector.min_area_px: must be in [1, 1e+08], got 0");
  EXPECT_EQ(config_error("cameras:\n  detector: {neck_depth_px: -1}\n"),
            "c.yaml:2:29: cameras.detector.neck_depth_px: must be in [0, 10000], got -1");
  // The rig is rectified by construction: not a key.
  EXPECT_EQ(config_error("cameras:\n  match: {rectified: false}\n"),
            "c.yaml:2:11: cameras.match.rectified: unknown key; valid keys here are: "
            "epipolar_tolerance_px");
}

TEST(ConfigErrors, EachClass) {
  EXPECT_EQ(config_error("vehicle:\n  dt: 0\n"),
            "c.yaml:2:7: vehicle.dt: must be in (0, 1] s, got 0");
  EXPECT_THAT(config_error("vehicle:\n  m_u: -3\n"),
              HasSubstr("c.yaml:2:8: vehicle.m_u: must be > 0"));
  EXPECT_EQ(config_error("vehicle:\n  integrator: rk5\n"),
            "c.yaml:2:15: vehicle.integrator: unknown value 'rk5'; expected one of euler, rk4 (did "
            "you mean 'rk4'?)");
  EXPECT_EQ(config_error("vehicel:\n  dt: 0.1\n"),
            "c.yaml:1:1: vehicel: unknown key; did you mean 'vehicle'?");
  EXPECT_EQ(config_error("seed: -1\n"),
            "c.yaml:1:7: seed: is '-1'; expected a non-negative whole number in decimal digits "
            "(no leading zero, no 0x)");
  // yaml-cpp alone reads these as 16 and 8.
  EXPECT_THAT(config_error("seed: 0x10\n"), HasSubstr("c.yaml:1:7: seed: is '0x10'"));
  EXPECT_THAT(config_error("env:\n  max_steps: 010\n"),
              HasSubstr("c.yaml:2:14: env.max_steps: is '010'; expected a whole number"));
  EXPECT_THAT(config_error("thrusters:\n  f_max: [50, 50, 50, 50, 50]\n"),
              HasSubstr("c.yaml:2:10: thrusters.f_max: has 5 numbers; expected a list of 6"));
  EXPECT_THAT(config_error("thrusters:\n  alpha: [0, 0, 0, 0]\n"), HasSubstr("thrusters.alpha"));
  EXPECT_THAT(config_error("reward:\n  k1: -1\n"),
              HasSubstr("c.yaml:2:7: reward.k1: must be >= 0, got -1"));
  EXPECT_THAT(config_error("vehicle:\n  hull:\n    size: [0.4, 0, 0.2]\n"),
              HasSubstr("c.yaml:3:11: vehicle.hull.size"));
}

TEST(ConfigErrors, EveryProblemIsInTheErrorAtItsLine) {
  try {
    parse_config("vehicle:\n  dt: 0\n  m_u: -3\nreward:\n  k1: -1\n", "c.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    const std::vector<LocatedIssue>& issues = e.issues();
    ASSERT_EQ(issues.size(), 3u) << e.what();
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("(and 2 more problem(s); check-config lists them all)"));
    const std::vector<std::pair<std::string, int>> want = {
        {"vehicle.dt", 2}, {"vehicle.m_u", 3}, {"reward.k1", 5}};
    for (const auto& [path, line] : want) {
      const auto it = std::find_if(issues.begin(), issues.end(),
                                   [&](const LocatedIssue& i) { return i.path == path; });
      ASSERT_NE(it, issues.end()) << path;
      EXPECT_EQ(it->file, "c.yaml");
      EXPECT_EQ(it->line, line) << path;
    }
  }
}

TEST(ConfigErrors, OverridesNameTheirOwnSourceTheRestTheBase) {
  try {
    parse_config("vehicle:\n  dt: 0\nreward:\n  k2: 1\n", "base.yaml", "{reward: {k1: -1}}",
                 "over");
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.issues().size(), 2u) << e.what();
    EXPECT_EQ(to_string(e.issues()[0]), "base.yaml:2:7: vehicle.dt: must be in (0, 1] s, got 0");
    EXPECT_EQ(e.issues()[1].file, "over");
    EXPECT_EQ(e.issues()[1].path, "reward.k1");
  }
  // Mappings merge key by key: the base's reward.k2 is kept beside the override's k1.
  const RunConfig c =
      parse_config("reward:\n  k2: 0.25\n", "base.yaml", "{reward: {k1: 0.5}}", "over");
  EXPECT_EQ(c.env.reward.k1, 0.5);
  EXPECT_EQ(c.env.reward.k2, 0.25);
}

TEST(EpisodeLimit, IsEnvMaxStepsAloneAndAnOldSecondLimitIsReadButNeverWritten) {
  const RunConfig c = parse_config("env:\n  max_steps: 120\n", "c.yaml");
  EXPECT_EQ(c.env.max_steps, 120);
  EXPECT_EQ(c.train.max_episode_steps, 0) << "the trainer adds no limit of its own";
  EXPECT_EQ(to_yaml(c).find("max_episode_steps"), std::string::npos);
  // As an earlier version wrote a run's config: the trainer's limit is obeyed.
  const RunConfig old = parse_config("train:\n  max_episode_steps: 40\n", "old.yaml");
  EXPECT_EQ(old.train.max_episode_steps, 40);
  EXPECT_EQ(old.env.max_steps, 800);
  EXPECT_EQ(to_yaml(old).find("max_episode_steps"), std::string::npos);
  EXPECT_THROW(parse_config("train:\n  max_episode_steps: -1\n", "bad.yaml"), ConfigError);
}

TEST(SensorSuite, UnknownSensorsAndRewardsThatNeedAMissingSensorAreRefusedAtTheirKeys) {
  try {
    parse_config("env:\n  sensors: {cameras_h: true, lidar: true}\n", "s.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lidar"), std::string::npos) << e.what();
  }
  try {
    parse_config("env:\n  sensors: {cameras_h: false, cameras_v: false, sonar: true}\n", "r.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("reward.avoidance: parallax_hv needs"), std::string::npos)
        << e.what();
  }
  // A suite is written out in full, so a run's config says what the vehicle had.
  const RunConfig c = parse_config(
      "env:\n  sensors: {cameras_v: false}\nreward: {avoidance: parallax_h}\n", "h.yaml");
  EXPECT_FALSE(c.env.sensors.cameras_v);
  EXPECT_NE(to_yaml(c).find("sonar: false"), std::string::npos) << to_yaml(c);
}

TEST(Files, UnreadableAndEmpty) {
  EXPECT_THROW(load_scenario("/no/such/file.yaml"), ConfigError);
  const std::string dir = std::string(AUVPLAN_TEST_TMP) + "/config_test";
  make_directories(dir);
  write_file_atomic(dir + "/empty.yaml", "\n  \n");
  try {
    load_config(dir + "/empty.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "/empty.yaml: the file is empty; expected a YAML mapping");
  }
}

TEST(RoundTrip, ResolvedYamlReadsBackToTheSameValues) {
  const ScenarioFile s = load_scenario(kConfigs + "/scenarios/paper_sim.yaml");
  const ScenarioFile s2 = parse_scenario(to_yaml(s), "again.yaml");
  EXPECT_EQ(to_yaml(s), to_yaml(s2));
  EXPECT_EQ(s2.scenario.obstacles[4].shape.center, s.scenario.obstacles[4].shape.center);
  const RunConfig c = load_config(kConfigs + "/paper.yaml");
  EXPECT_EQ(c.scenario_path,
            fs::path(kConfigs + "/scenarios/paper_sim.yaml").lexically_normal().string());
  const RunConfig c2 = parse_config(to_yaml(c), "again.yaml");
  EXPECT_EQ(to_yaml(c), to_yaml(c2));
}

// Every shipped YAML file loads and validates.
class ShippedFile : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedFile, LoadsAndValidates) {
  const std::string path = GetParam();
  if (detect_file_kind(path) == FileKind::scenario) {
    EXPECT_NO_THROW(load_scenario(path));
  } else {
    const RunConfig c = load_config(path);
    if (!c.scenario_path.empty()) {
      EXPECT_NO_THROW(load_scenario(c.scenario_path));
    }
  }
}

std::vector<std::string> shipped_files() {
  std::vector<std::string> out;
  // Experiment files are another format (tests/experiment loads them).
  const fs::path experiments = fs::path(kConfigs) / "experiments";
  for (const auto& e : fs::recursive_directory_iterator(kConfigs))
    if (e.path().extension() == ".yaml" && e.path().parent_path() != experiments)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedFile, ::testing::ValuesIn(shipped_files()),
                         [](const auto& p) {
                           std::string n = fs::relative(p.param, kConfigs).string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace auvplan::io
