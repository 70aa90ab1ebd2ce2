#include "auvplan/env/auv_env.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <tuple>

#include "auvplan/core/angles.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/world/scenario.hpp"
#include "support/byte_stream.hpp"
#include "support/tolerance.hpp"

namespace auvplan::env {
namespace {

AuvEnv make_env(EnvParams params = {}) {
  return AuvEnv(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, params);
}

/// A PD autopilot: climb to the target depth (above every column, clear of both
/// spheres on the straight line), turn towards the target, then cruise there.
Vec4 autopilot(const AuvEnv& env) {
  const auto& x = env.simulator().state();
  const Vec3 target = env.simulator().scenario().target.position;
  const Vec3 d = target - x.eta.head<3>();
  const double heading = std::atan2(d.y(), d.x());
  const double e_psi = wrap_angle(heading - x.eta(3));
  const bool climbing = x.eta(2) < target.z() - 0.3;
  const double speed =
      (climbing || std::abs(e_psi) > 0.3) ? 0.0 : std::clamp(0.4 * d.head<2>().norm(), 0.0, 0.5);
  Vec4 tau;
  tau(0) = std::clamp(80.0 * (speed - x.nu(0)) + (16.0 + 29.4 * speed) * speed, -40.0, 60.0);
  tau(1) = std::clamp(-60.0 * x.nu(1), -20.0, 20.0);
  tau(2) = std::clamp(60.0 * d.z() - 50.0 * x.nu(2), -40.0, 40.0);
  tau(3) = std::clamp(30.0 * e_psi - 40.0 * x.nu(3), -15.0, 15.0);
  return tau;
}

TEST(AuvEnv, ScriptedPolicyReachesTheTargetOnThePaperScenario) {
  AuvEnv env = make_env();
  Eigen::VectorXf obs(env.observation_size());
  env.reset(7, obs);
  rl::StepOutcome o;
  double min_clearance = 1e9;
  int k = 0;
  for (; k < 800 && !o.terminated && !o.truncated; ++k) {
    o = env.step_tau(autopilot(env), obs);
    min_clearance = std::min(min_clearance, env.simulator().clearance().min_clearance);
  }
  EXPECT_EQ(env.info().end, EpisodeEnd::reached_target);
  EXPECT_TRUE(o.terminated);
  EXPECT_FALSE(o.truncated);
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_LE(env.info().distance_to_target, 0.5);
  // Under buoy 3 the link is far above SNR_th (the predictor learned the channel on the way).
  EXPECT_GT(env.info().snr_max_db, env.params().reward.snr_threshold_db);
  EXPECT_LT(k, 500);
}

TEST(AuvEnv, PaperObservationEntriesMeanWhatTheyAreNamed) {
  AuvEnv env = make_env();
  ASSERT_EQ(env.observation_size(), 11);
  const auto names = env.observation_names();
  ASSERT_EQ(names.size(), 11u);
  EXPECT_EQ(names[0], "x");
  EXPECT_EQ(names[8], "theta_h_sum");
  Eigen::VectorXf obs(11);
  env.reset(1, obs);
  Vec4 tau(20, 0, 10, 3);
  for (int k = 0; k < 30; ++k) env.step_tau(tau, obs);
  const auto& x = env.simulator().state();
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(obs(i), static_cast<float>(x.eta(i)));
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(obs(4 + i), static_cast<float>(x.nu(i)));
  EXPECT_FLOAT_EQ(obs(8), static_cast<float>(env.info().parallax_h_sum));
  EXPECT_FLOAT_EQ(obs(9), static_cast<float>(env.info().parallax_v_sum));
  EXPECT_FLOAT_EQ(obs(10), static_cast<float>((env.info().snr_max_db - 25.0) / 10.0));
  // SNR_max is the max over buoys of the prediction.
  double best = -1e9;
  for (double v : env.info().snr_pred_db) best = std::max(best, v);
  EXPECT_DOUBLE_EQ(env.info().snr_max_db, best);
}

TEST(AuvEnv, GeneralObservationPutsTheTargetInTheBodyFrame) {
  EnvParams p;
  p.observation = ObservationPreset::general;
  world::ScenarioParams s = world::paper_scenario();
  s.start.eta(3) = kPi / 2;  // facing +y
  AuvEnv env(VehicleConfig{}, s, channel::ChannelParams{}, p);
  ASSERT_EQ(env.observation_size(), 13);
  Eigen::VectorXf obs(13);
  env.reset(1, obs);
  // Target (10, 9.5, -1) from (0, 0, -3) facing +y: 9.5 ahead, 10 to starboard (-y body), 2 up.
  EXPECT_NEAR(obs(0), 9.5f, test::tol::kFloatOrder10);
  EXPECT_NEAR(obs(1), -10.0f, test::tol::kFloatOrder10);
  EXPECT_NEAR(obs(2), 2.0f, test::tol::kFloatOrder10);
  EXPECT_NEAR(obs(11), static_cast<float>(env.info().sonar.range / p.sonar.max_range),
              test::tol::kFloat);
}

TEST(AuvEnv, EpisodesEndForTheStatedReasons) {
  Eigen::VectorXf obs(11);
  {  // Straight ahead at the start depth runs into C2 = [3, 0.5, 0.7, 2.7] (top at -1.3).
    AuvEnv env = make_env();
    env.reset(1, obs);
    rl::StepOutcome o;
    for (int k = 0; k < 800 && !o.terminated; ++k) o = env.step_tau(Vec4(40, 0, 0, 0), obs);
    EXPECT_EQ(env.info().end, EpisodeEnd::collision);
    EXPECT_TRUE(o.terminated);
    EXPECT_LT(env.info().reward.terminal, 0.0);
  }
  {  // Backwards out of the workspace (bounds start at x = -1).
    AuvEnv env = make_env();
    env.reset(1, obs);
    rl::StepOutcome o;
    for (int k = 0; k < 800 && !o.terminated; ++k) o = env.step_tau(Vec4(-40, 0, 0, 0), obs);
    EXPECT_EQ(env.info().end, EpisodeEnd::out_of_bounds);
  }
  {  // Holding still until the step limit k_m truncates (not terminates) the episode.
    EnvParams p;
    p.max_steps = 25;
    AuvEnv env = make_env(p);
    env.reset(1, obs);
    rl::StepOutcome o;
    int k = 0;
    while (!o.terminated && !o.truncated) o = env.step_tau(Vec4::Zero(), obs), ++k;
    EXPECT_EQ(k, 25);
    EXPECT_TRUE(o.truncated);
    EXPECT_FALSE(o.terminated);
    EXPECT_EQ(env.info().end, EpisodeEnd::step_limit);
  }
}

TEST(AuvEnv, RewardBreakdownMatchesEquation20) {
  AuvEnv env = make_env();
  Eigen::VectorXf obs(11);
  env.reset(2, obs);
  const rl::StepOutcome o = env.step_tau(Vec4(10, 0, 5, 1), obs);
  const auto& r = env.info().reward;
  EXPECT_DOUBLE_EQ(o.reward, r.total);
  EXPECT_DOUBLE_EQ(r.total, r.track + r.avoid + r.comm + r.terminal);
  const auto& x = env.simulator().state();
  Vec8 e;
  e << x.eta(0) - 10.0, x.eta(1) - 9.5, x.eta(2) + 1.0, x.eta(3), x.nu(0), x.nu(1), x.nu(2),
      x.nu(3);
  EXPECT_NEAR(r.track, -0.7 * e.norm(), test::tol::kDouble);
  EXPECT_NEAR(r.avoid, -0.01 * (env.info().parallax_h_sum + env.info().parallax_v_sum),
              test::tol::kDouble);
  // At the start SNR_max (about 18.8 dB) is below SNR_th = 25 dB: eq. (19) applies.
  ASSERT_LT(env.info().snr_max_db, 25.0);
  EXPECT_NEAR(r.comm, -10.0 * std::pow(10.0, -env.info().snr_max_db / 10.0), test::tol::kDouble);
}

/// Steps a and b with the same wrench, tau_of(k, a) for k in [first, last), and
/// asserts that rewards and observations stay bit-identical.
template <class TauOf>
void expect_same_continuation(AuvEnv& a, Eigen::VectorXf& oa, AuvEnv& b, Eigen::VectorXf& ob,
                              int first, int last, TauOf tau_of) {
  for (int k = first; k < last; ++k) {
    const Vec4 tau = tau_of(k, a);
    const rl::StepOutcome ra = a.step_tau(tau, oa);
    const rl::StepOutcome rb = b.step_tau(tau, ob);
    ASSERT_EQ(ra.reward, rb.reward) << k;
    ASSERT_TRUE((oa.array() == ob.array()).all()) << k;
  }
}

Vec4 autopilot_step(int /*k*/, const AuvEnv& env) { return autopilot(env); }

TEST(AuvEnv, ResetIsDeterministicAndSaveLoadResumesExactly) {
  AuvEnv a = make_env(), b = make_env();
  Eigen::VectorXf oa(11), ob(11);
  a.reset(5, oa);
  for (int k = 0; k < 37; ++k) a.step_tau(autopilot(a), oa);
  ::auvplan::test::ByteStream ss;
  a.save_state(ss);
  b.reset(99, ob);
  b.load_state(ss);
  expect_same_continuation(a, oa, b, ob, 0, 40, autopilot_step);
  // Same seed, same episode.
  AuvEnv c = make_env();
  Eigen::VectorXf oc(11);
  c.reset(5, oc);
  a.reset(5, oa);
  EXPECT_TRUE((oa.array() == oc.array()).all());
}

/// The paper's water with only the given obstacles; the vehicle at (0, 0, -3) facing yaw psi.
world::ScenarioParams open_water(std::vector<world::Obstacle> obstacles, double psi) {
  world::ScenarioParams s = world::paper_scenario();
  s.obstacles = std::move(obstacles);
  s.start.eta = Vec4(0.0, 0.0, -3.0, psi);
  return s;
}

EnvParams with_proximity(int sectors) {
  EnvParams p;
  p.observation = ObservationPreset::general;
  p.proximity_sectors = sectors;
  p.proximity_range = 3.0;
  return p;
}

EnvParams general_with_hold(double hold_s) {
  EnvParams p;
  p.observation = ObservationPreset::general;
  p.parallax_hold_s = hold_s;
  return p;
}

/// Straight ahead at the start depth: C2 comes into the cameras' window, then
/// (turning hard) leaves it, so the sector readings rise and fall back to zero.
Vec4 towards_c2_then_turn(int k) { return k < 25 ? Vec4(30, 0, 0, 0) : Vec4(-30, 0, 0, 40); }

TEST(AuvEnv, WithoutAHoldTheSectorParallaxIsThisStepsReading) {
  AuvEnv env = make_env(general_with_hold(0.0));
  Eigen::VectorXf obs(13);
  env.reset(1, obs);
  double seen = 0.0;
  for (int k = 0; k < 60; ++k) {
    env.step_tau(towards_c2_then_turn(k), obs);
    const Vec4& sec = env.info().parallax_sectors;
    double hl = 0, hr = 0, vu = 0, vd = 0;  // the definition, from the per-obstacle readings
    for (const auto& px : env.info().parallax) {
      hl = std::max(hl, px.theta_h_left), hr = std::max(hr, px.theta_h_right);
      vu = std::max(vu, px.theta_v_up), vd = std::max(vd, px.theta_v_down);
    }
    ASSERT_EQ(sec, Vec4(hl, hr, vu, vd)) << k;
    ASSERT_EQ(env.info().parallax_held, sec) << k;
    seen = std::max(seen, sec.maxCoeff());
  }
  EXPECT_GT(seen, 0.05);  // the manoeuvre does see C2
}

TEST(AuvEnv, AHeldParallaxDecaysByExpMinusDtOverTheHoldAfterTheObstacleLeaves) {
  const double hold = 1.5;
  AuvEnv env = make_env(general_with_hold(hold));
  Eigen::VectorXf obs(13);
  env.reset(1, obs);
  const double decay = std::exp(-env.simulator().dt() / hold);
  Vec4 held = env.info().parallax_sectors;
  int decaying_steps = 0;
  for (int k = 0; k < 80; ++k) {
    env.step_tau(towards_c2_then_turn(k), obs);
    const Vec4& sec = env.info().parallax_sectors;
    held = sec.cwiseMax(decay * held);  // the recurrence, independently
    for (int i = 0; i < 4; ++i) {
      ASSERT_DOUBLE_EQ(env.info().parallax_held(i), held(i)) << k;
      ASSERT_FLOAT_EQ(obs(7 + i), static_cast<float>(held(i))) << k;
    }
    if (sec.maxCoeff() == 0.0 && held.maxCoeff() > 0.0) ++decaying_steps;
  }
  // C2 left the window and its reading was remembered for a while, not dropped at once.
  EXPECT_GT(decaying_steps, 10);
}

TEST(AuvEnv, SaveLoadKeepsTheHeldParallax) {
  AuvEnv a = make_env(general_with_hold(2.0)), b = make_env(general_with_hold(2.0));
  Eigen::VectorXf oa(13), ob(13);
  a.reset(5, oa);
  int k = 0;
  for (; k < 40; ++k) a.step_tau(towards_c2_then_turn(k), oa);
  ASSERT_GT(a.info().parallax_held.maxCoeff(),
            a.info().parallax_sectors.maxCoeff());  // a memory to lose
  ::auvplan::test::ByteStream ss;
  a.save_state(ss);
  b.reset(99, ob);
  b.load_state(ss);
  expect_same_continuation(a, oa, b, ob, k, 70,
                           [](int i, const AuvEnv&) { return towards_c2_then_turn(i); });
}

TEST(AuvEnv, AnEnvStateOfTheFirstLayoutIsStillRead) {
  // AUVENV01 is AUVENV02 without the held parallax (four doubles at the end).
  AuvEnv a = make_env(), b = make_env();
  Eigen::VectorXf oa(11), ob(11);
  a.reset(5, oa);
  for (int k = 0; k < 30; ++k) a.step_tau(autopilot(a), oa);
  ::auvplan::test::ByteStream v2;
  a.save_state(v2);
  std::string bytes = v2.str();
  ASSERT_EQ(bytes.substr(0, 8), "AUVENV02");
  bytes.replace(0, 8, "AUVENV01");
  bytes.resize(bytes.size() - 4 * sizeof(double));
  ::auvplan::test::ByteStream v1(bytes);
  b.reset(99, ob);
  b.load_state(v1);
  expect_same_continuation(a, oa, b, ob, 0, 20, autopilot_step);
  ::auvplan::test::ByteStream other(std::string("AUVENV09") + bytes.substr(8));
  EXPECT_THROW(b.load_state(other), IoError);
}

TEST(AuvEnv, AParallaxHoldNeedsTheGeneralObservation) {
  EnvParams p;
  p.parallax_hold_s = 1.0;
  const std::string paper = format_issues(validate(p));
  EXPECT_NE(paper.find("env.parallax_hold_s"), std::string::npos) << paper;
  EXPECT_NE(paper.find("general"), std::string::npos) << paper;
  p = general_with_hold(-0.5);
  EXPECT_NE(format_issues(validate(p)).find("env.parallax_hold_s: must be >= 0"),
            std::string::npos);
  EXPECT_TRUE(validate(general_with_hold(1.0)).empty());
  EnvParams q = with_proximity(2);
  EXPECT_NE(format_issues(validate(q)).find("env.proximity_sectors: must be 0 (off) or 3..64"),
            std::string::npos);
  q = with_proximity(8);
  q.observation = ObservationPreset::paper;
  EXPECT_NE(format_issues(validate(q)).find("general observation only"), std::string::npos);
}

/// Water that does not absorb, so the detector sees obstacles whole, in front of a blue-green
/// background, with a little sensor noise.
perception::WaterParams clear_water() {
  perception::WaterParams w;
  w.attenuation.setZero();
  w.backscatter = Vec3(0.1, 0.3, 0.4);
  w.ambient = 1.0;
  w.noise_sigma = 1.0;
  return w;
}

/// The general preset at 320 x 240 (the rig scaled, so a picture is cheap), cameras `source`.
EnvParams small_cameras(CameraSource source) {
  EnvParams p;
  p.observation = ObservationPreset::general;
  p.cameras.intrinsics.width = 320;
  p.cameras.intrinsics.height = 240;
  p.cameras.intrinsics.f_px *= 0.5;
  p.cameras.intrinsics.cx *= 0.5;
  p.cameras.intrinsics.cy *= 0.5;
  p.camera_source = source;
  return p;
}

/// Pictures A and B of `scene` from its start through small_cameras' rig (noise from Rng(1)),
/// detected and matched.
perception::PairMeasurement measure_horizontal_pair(const world::ScenarioParams& scene,
                                                    const perception::WaterParams& water) {
  const vision::StereoRig rig(small_cameras(CameraSource::rendered).cameras);
  const perception::Renderer renderer(rig, water);
  perception::RenderedView a, b;
  Rng noise(1);
  renderer.render(scene, scene.start.eta, vision::Camera::a, noise, a);
  renderer.render(scene, scene.start.eta, vision::Camera::b, noise, b);
  return perception::measure_pair(rig, vision::StereoPair::horizontal, a.image, b.image);
}

// Two spheres ahead, a near one to port and below the rig, a far one to starboard and above,
// in water that does not absorb (so the detector sees them whole): the pictures give each
// sector's parallax within 1 deg of the geometric value (the near and far values differ by
// more than 2 deg, so a swapped side would fail), and the same sums in (18); the per-obstacle
// readings, which the pictures cannot attribute, stay 0.
TEST(AuvEnv, RenderedCamerasGiveTheGeometricParallaxOfClearlySeenObstacles) {
  const std::vector<world::Obstacle> obstacles = {
      {"port_low", ObstacleShape::sphere(Vec3(2.5, 0.5, -3.3), 0.25)},
      {"starboard_high", ObstacleShape::sphere(Vec3(4.5, -0.9, -2.5), 0.3)}};
  const perception::WaterParams clear = clear_water();
  const world::ScenarioParams water = open_water(obstacles, 0.0);
  AuvEnv geometric(VehicleConfig{}, water, channel::ChannelParams{},
                   small_cameras(CameraSource::geometric));
  AuvEnv rendered(VehicleConfig{}, water, channel::ChannelParams{},
                  small_cameras(CameraSource::rendered), clear);
  Eigen::VectorXf obs_g(geometric.observation_size()), obs_r(rendered.observation_size());
  geometric.reset(1, obs_g);
  rendered.reset(1, obs_r);
  const StepInfo& g = geometric.info();
  const StepInfo& r = rendered.info();
  const double deg = kPi / 180.0;
  ASSERT_GT(g.parallax_sectors.minCoeff(), 1.0 * deg);  // each sector sees one sphere
  ASSERT_GT(std::abs(g.parallax_sectors(0) - g.parallax_sectors(1)), 2.0 * deg);
  ASSERT_GT(std::abs(g.parallax_sectors(2) - g.parallax_sectors(3)), 2.0 * deg);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(r.parallax_sectors(k) / deg, g.parallax_sectors(k) / deg, 1.0) << k;
  EXPECT_NEAR(r.parallax_h_sum / deg, g.parallax_h_sum / deg, 2.0);
  EXPECT_NEAR(r.parallax_v_sum / deg, g.parallax_v_sum / deg, 2.0);
  for (const vision::ObstacleParallax& px : r.parallax) EXPECT_EQ(px.theta_h, 0.0);
  // The pictures' noise is seeded by the episode: the same seed, the same observation.
  AuvEnv again(VehicleConfig{}, water, channel::ChannelParams{},
               small_cameras(CameraSource::rendered), clear);
  Eigen::VectorXf obs_again(again.observation_size());
  again.reset(1, obs_again);
  EXPECT_TRUE((obs_again.array() == obs_r.array()).all());
  rendered.step_tau(Vec4(10, 0, 0, 0), obs_r);
  again.step_tau(Vec4(10, 0, 0, 0), obs_again);
  EXPECT_TRUE((obs_again.array() == obs_r.array()).all());
}

// cameras.parallax_model: shapes on a sphere that the pictures' port border cuts: the points
// model's blob points miss the face nearest the rig and read about 0.9 deg low; the sphere
// fitted to the outlines gives eq. (17) over its surface, within 0.1 deg of the geometric
// value in both pairs' sums. Two threads give the same observation bit for bit.
TEST(AuvEnv, RenderedCamerasWithFittedShapesGiveTheGeometricParallax) {
  const world::ScenarioParams water =
      open_water({{"cut", ObstacleShape::sphere(Vec3(2.5, 1.3, -3.0), 0.5)}}, 0.0);
  EnvParams points = small_cameras(CameraSource::rendered);
  EnvParams shapes = points;
  shapes.parallax_model = perception::ParallaxModel::shapes;
  AuvEnv geometric(VehicleConfig{}, water, channel::ChannelParams{},
                   small_cameras(CameraSource::geometric));
  AuvEnv by_points(VehicleConfig{}, water, channel::ChannelParams{}, points, clear_water());
  AuvEnv by_shapes(VehicleConfig{}, water, channel::ChannelParams{}, shapes, clear_water());
  shapes.camera_threads = 2;
  AuvEnv two_threads(VehicleConfig{}, water, channel::ChannelParams{}, shapes, clear_water());
  Eigen::VectorXf obs_g(geometric.observation_size()), obs_p(by_points.observation_size()),
      obs_s(by_shapes.observation_size()), obs_2(two_threads.observation_size());
  geometric.reset(1, obs_g);
  by_points.reset(1, obs_p);
  by_shapes.reset(1, obs_s);
  two_threads.reset(1, obs_2);
  const StepInfo& g = geometric.info();
  const double deg = kPi / 180.0;
  ASSERT_GT(g.parallax_h_sum, 5.0 * deg);
  ASSERT_GT(g.parallax_v_sum, 4.0 * deg);
  EXPECT_NEAR(by_shapes.info().parallax_h_sum / deg, g.parallax_h_sum / deg, 0.1);
  EXPECT_NEAR(by_shapes.info().parallax_v_sum / deg, g.parallax_v_sum / deg, 0.1);
  EXPECT_LT(by_points.info().parallax_h_sum, g.parallax_h_sum - 0.5 * deg);
  EXPECT_LT(by_points.info().parallax_v_sum, g.parallax_v_sum - 0.5 * deg);
  EXPECT_TRUE((obs_2.array() == obs_s.array()).all());
}

// A column whose top is 1 m below the rig: its lit lid and shaded wall are two blobs and two
// matches in A and B, one obstacle in (18)'s sum, which takes the larger of the two.
TEST(AuvEnv, RenderedCamerasCountAColumnsLidAndWallOnce) {
  world::ScenarioParams water = open_water({}, 0.0);
  water.start.eta.z() = -1.5;
  water.obstacles = {{"C", ObstacleShape::column(Vec3(3.0, 0.0, water.floor_z), 0.4, 1.5)}};
  const EnvParams p = small_cameras(CameraSource::rendered);
  perception::WaterParams noiseless;  // so the env's pictures are these, whatever its noise draws
  noiseless.noise_sigma = 0.0;
  AuvEnv env(VehicleConfig{}, water, channel::ChannelParams{}, p, noiseless);
  Eigen::VectorXf obs(env.observation_size());
  env.reset(1, obs);
  const perception::PairMeasurement m = measure_horizontal_pair(water, noiseless);
  ASSERT_EQ(m.matches.size(), 2u);
  const double lid = m.matches[0].theta_windowed, wall = m.matches[1].theta_windowed;
  ASSERT_GT(std::min(lid, wall), 0.0);
  for (const perception::MatchedObstacle& match : m.matches)  // both count: 2.5-3 m away
    ASSERT_LT(match.nearest_rig.norm(), std::min(water.sensing_range, 4.0));
  EXPECT_DOUBLE_EQ(env.info().parallax_h_sum, std::max(lid, wall));
}

// cameras.threads: 2 measures the vertical pair on a second thread; each picture's noise is
// drawn from the state one thread reaches, so ten steps give the same observations and
// sector readings bit for bit as one thread. 0 or 3 threads are refused by name.
TEST(AuvEnv, RenderedCamerasOnTwoThreadsGiveWhatOneGives) {
  const std::vector<world::Obstacle> obstacles = {
      {"port_low", ObstacleShape::sphere(Vec3(2.5, 0.5, -3.3), 0.25)},
      {"starboard_high", ObstacleShape::sphere(Vec3(4.5, -0.9, -2.5), 0.3)}};
  const world::ScenarioParams water = open_water(obstacles, 0.0);
  EnvParams two = small_cameras(CameraSource::rendered);
  two.camera_threads = 2;
  AuvEnv one_thread(VehicleConfig{}, water, channel::ChannelParams{},
                    small_cameras(CameraSource::rendered));
  AuvEnv two_threads(VehicleConfig{}, water, channel::ChannelParams{}, two);
  Eigen::VectorXf obs_1(one_thread.observation_size()), obs_2(two_threads.observation_size());
  one_thread.reset(3, obs_1);
  two_threads.reset(3, obs_2);
  for (int step = 0; step < 10; ++step) {
    EXPECT_TRUE((obs_1.array() == obs_2.array()).all()) << step;
    EXPECT_EQ(one_thread.info().parallax_sectors, two_threads.info().parallax_sectors) << step;
    EXPECT_EQ(one_thread.info().parallax_v_sum, two_threads.info().parallax_v_sum) << step;
    one_thread.step_tau(Vec4(20, 0, 5, 1), obs_1);
    two_threads.step_tau(Vec4(20, 0, 5, 1), obs_2);
  }
  ASSERT_GT(one_thread.info().parallax_h_sum, 0.0);  // the pictures did show the spheres
  ASSERT_GT(one_thread.info().parallax_v_sum, 0.0);
  for (const int threads : {0, 3}) {
    two.camera_threads = threads;
    EXPECT_NE(format_issues(validate(two)).find("cameras.threads: must be 1 or 2"),
              std::string::npos)
        << threads;
  }
}

// A picture shows a sphere at any distance; the rendered cameras count it only where the
// geometric ones do (its stereo depth within Upsilon = 5 m and the sensing range), so a
// sphere 3.2 m away counts at a sensing range of 5 m and not at 2.5 m (what the range test
// decides: without it the pictures give 5.4 deg), and one 6.7 m away (beyond Upsilon, which
// Corollary 2's window also rejects) counts at neither source with a sensing range of 10 m.
TEST(AuvEnv, RenderedCamerasCountOnlyMatchesWithinTheGeometricRange) {
  const perception::WaterParams clear = clear_water();
  const auto h_sum = [&](double x, double sensing_range, CameraSource source) {
    world::ScenarioParams water =
        open_water({{"S", ObstacleShape::sphere(Vec3(x, 0.3, -3.2), 0.3)}}, 0.0);
    water.sensing_range = sensing_range;
    AuvEnv env(VehicleConfig{}, water, channel::ChannelParams{}, small_cameras(source), clear);
    Eigen::VectorXf obs(env.observation_size());
    env.reset(1, obs);
    return env.info().parallax_h_sum * 180.0 / kPi;
  };
  for (const CameraSource source : {CameraSource::geometric, CameraSource::rendered}) {
    const std::string name = to_string(source);
    EXPECT_GT(h_sum(3.5, 5.0, source), 3.0) << name;
    EXPECT_EQ(h_sum(3.5, 2.5, source), 0.0) << name;
    EXPECT_EQ(h_sum(7.0, 10.0, source), 0.0) << name;
  }
  // The far sphere is in the pictures and matched, its centre 6.78 m from the rig by stereo
  // depth (7 - 0.23 m ahead, 0.3 m to port, 0.2 m down) and its radius from the blob's
  // width: the range test, not the detector, leaves it out.
  const world::ScenarioParams far =
      open_water({{"S", ObstacleShape::sphere(Vec3(7.0, 0.3, -3.2), 0.3)}}, 0.0);
  const perception::PairMeasurement m = measure_horizontal_pair(far, clear);
  ASSERT_EQ(m.matches.size(), 1u);
  EXPECT_NEAR(m.matches[0].centre_rig.norm(), 6.78, 0.2);  // the sphere's centre
  EXPECT_NEAR(m.matches[0].half_width_m, 0.3, 0.05);       // its radius
}

// cameras.detector reaches the rendered source: a smallest blob larger than the picture
// leaves nothing to match, so the sphere that reads > 3 deg by default reads 0; and a bad
// detector is refused with its path.
TEST(AuvEnv, RenderedCamerasUseTheConfiguredDetector) {
  const perception::WaterParams clear = clear_water();
  const world::ScenarioParams water =
      open_water({{"S", ObstacleShape::sphere(Vec3(3.5, 0.3, -3.2), 0.3)}}, 0.0);
  const auto h_sum = [&](const EnvParams& p) {
    AuvEnv env(VehicleConfig{}, water, channel::ChannelParams{}, p, clear);
    Eigen::VectorXf obs(env.observation_size());
    env.reset(1, obs);
    return env.info().parallax_h_sum * 180.0 / kPi;
  };
  EnvParams p = small_cameras(CameraSource::rendered);
  EXPECT_GT(h_sum(p), 3.0);
  p.detector.min_area_px = 320 * 240 + 1;
  EXPECT_EQ(h_sum(p), 0.0);
  p.detector.min_area_px = 0;
  EXPECT_NE(format_issues(validate(p)).find("cameras.detector.min_area_px: must be in [1"),
            std::string::npos);
  p = small_cameras(CameraSource::rendered);
  p.match.rectified = false;
  EXPECT_NE(format_issues(validate(p)).find("cameras.match.rectified: must be true"),
            std::string::npos);
}

TEST(AuvEnv, ProximitySectorsReadTheRangeToAnObstacleBesideOrBehind) {
  // A sphere 2 m to port (+y), a column 2 m astern (-x): both outside the cameras' view.
  const std::vector<world::Obstacle> obstacles = {
      {"S", ObstacleShape::sphere(Vec3(0.0, 2.0, -3.0), 0.5)},
      {"C", ObstacleShape::column(Vec3(-2.0, 0.0, -4.0), 0.5, 3.0)}};
  AuvEnv env(VehicleConfig{}, open_water(obstacles, 0.0), channel::ChannelParams{},
             with_proximity(8));
  ASSERT_EQ(env.observation_size(), 21);
  EXPECT_EQ(env.observation_names()[13 + 2], "proximity_2_rel");
  Eigen::VectorXf obs(21);
  env.reset(1, obs);
  const auto& prox = env.info().proximity;
  // Sector k looks along yaw 2 pi k / 8 (half-angle 22.5 deg): 2 is port, 4 astern.
  // The sphere subtends asin(0.5 / 2) = 14.5 deg about port, the column atan(0.5 / 2) astern.
  const std::vector<double> expected = {3.0, 3.0, 1.5, 3.0, 1.5, 3.0, 3.0, 3.0};
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(prox[static_cast<std::size_t>(k)], expected[static_cast<std::size_t>(k)],
                test::tol::kAccumulated)
        << k;
    EXPECT_FLOAT_EQ(obs(13 + k), static_cast<float>(expected[static_cast<std::size_t>(k)] / 3.0))
        << k;
  }
  // Turned to face the sphere (yaw pi/2), the same water reads it ahead and the column (-x) to
  // port.
  AuvEnv turned(VehicleConfig{}, open_water(obstacles, kPi / 2), channel::ChannelParams{},
                with_proximity(8));
  turned.reset(1, obs);
  EXPECT_NEAR(turned.info().proximity[0], 1.5, test::tol::kAccumulated);
  EXPECT_NEAR(turned.info().proximity[2], 1.5, test::tol::kAccumulated);
  EXPECT_NEAR(turned.info().proximity[4], 3.0, test::tol::kAccumulated);
  EXPECT_NEAR(turned.info().proximity[6], 3.0, test::tol::kAccumulated);
}

TEST(AuvEnv, NoProximitySectorReadsLessThanTheDistanceToTheNearestSolid) {
  AuvEnv env = make_env(with_proximity(6));
  Eigen::VectorXf obs(19);
  env.reset(3, obs);
  int seen = 0;
  for (int k = 0; k < 300; ++k) {
    env.step_tau(Vec4(25, 0, 4, k < 150 ? 6 : -6), obs);
    if (env.info().end != EpisodeEnd::running) break;
    const Vec3 p = env.simulator().state().eta.head<3>();
    double nearest = 3.0;
    for (const auto& o : env.simulator().scenario().obstacles)
      nearest = std::min(nearest, o.shape.distance_to(p));
    const double reading =
        *std::min_element(env.info().proximity.begin(), env.info().proximity.end());
    ASSERT_GE(reading, nearest - 1e-9) << k;
    if (reading < 3.0) ++seen;
  }
  EXPECT_GT(seen, 20);  // the path passes obstacles within range
}

EnvParams with_suite(ObservationPreset preset, bool cameras_h, bool cameras_v, bool sonar) {
  EnvParams p;
  p.observation = preset;
  p.sensors.cameras_h = cameras_h;
  p.sensors.cameras_v = cameras_v;
  p.sensors.sonar = sonar;
  if (!cameras_h) p.reward.avoidance = reward::AvoidanceMode::sonar;
  if (cameras_h && !cameras_v) p.reward.avoidance = reward::AvoidanceMode::parallax_h;
  if (!sonar && p.reward.avoidance == reward::AvoidanceMode::sonar)
    p.reward.avoidance = reward::AvoidanceMode::off;
  return p;
}

bool named(const AuvEnv& env, const std::string& fragment) {
  for (const std::string& n : env.observation_names())
    if (n.find(fragment) != std::string::npos) return true;
  return false;
}

Eigen::VectorXf first_observation(const world::ScenarioParams& water, const EnvParams& p) {
  AuvEnv env(VehicleConfig{}, water, channel::ChannelParams{}, p);
  Eigen::VectorXf obs(env.observation_size());
  env.reset(1, obs);
  return obs;
}

TEST(AuvEnv, AVehicleWithoutCamerasObservesNothingOnlyTheCamerasSee) {
  // Ahead and 21.8 deg to port: in both cameras' window, outside the sonar's 15 deg cone
  // (the sphere subtends asin(0.3 / 3.23) = 5.3 deg about its centre line).
  const world::ScenarioParams seen =
      open_water({{"S", ObstacleShape::sphere(Vec3(3.0, 1.2, -3.0), 0.3)}}, 0.0);
  const world::ScenarioParams empty = open_water({}, 0.0);
  for (ObservationPreset preset : {ObservationPreset::paper, ObservationPreset::general}) {
    const EnvParams sonar_only = with_suite(preset, false, false, true);
    const EnvParams full = with_suite(preset, true, true, true);
    const AuvEnv env(VehicleConfig{}, seen, channel::ChannelParams{}, sonar_only);
    EXPECT_FALSE(named(env, "theta")) << to_string(preset);
    EXPECT_TRUE(named(env, "sonar_range_rel")) << to_string(preset);
    EXPECT_EQ(env.observation_size(), static_cast<int>(env.observation_names().size()));
    // The cameras see the sphere (the full suite's observation changes) ...
    EXPECT_NE(first_observation(seen, full), first_observation(empty, full)) << to_string(preset);
    // ... the sonar does not, so without cameras nothing changes, bit for bit.
    const Eigen::VectorXf a = first_observation(seen, sonar_only),
                          b = first_observation(empty, sonar_only);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())),
              0)
        << to_string(preset);
  }
}

TEST(AuvEnv, EachSuiteObservesExactlyItsSensorsEntriesOfTheFullObservation) {
  // On the paper scenario, after a stretch of autopilot, every suite's observation is the
  // full suite's with the missing sensors' entries taken out.
  for (ObservationPreset preset : {ObservationPreset::paper, ObservationPreset::general}) {
    AuvEnv full(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{},
                with_suite(preset, true, true, true));
    Eigen::VectorXf full_obs(full.observation_size());
    full.reset(5, full_obs);
    for (int k = 0; k < 60; ++k) full.step_tau(autopilot(full), full_obs);
    const std::vector<std::string> full_names = full.observation_names();
    for (const auto& [h, v, sonar] :
         {std::tuple{true, false, false}, std::tuple{false, true, false},
          std::tuple{false, false, true}, std::tuple{true, true, false}}) {
      AuvEnv part(VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{},
                  with_suite(preset, h, v, sonar));
      Eigen::VectorXf obs(part.observation_size());
      part.reset(5, obs);
      for (int k = 0; k < 60; ++k) part.step_tau(autopilot(part), obs);
      const std::vector<std::string> names = part.observation_names();
      ASSERT_EQ(static_cast<int>(names.size()), part.observation_size());
      EXPECT_EQ(named(part, "theta_h"), h);
      EXPECT_EQ(named(part, "theta_v"), v);
      EXPECT_EQ(named(part, "sonar"), sonar);
      for (std::size_t i = 0; i < names.size(); ++i) {
        const auto at = std::find(full_names.begin(), full_names.end(), names[i]);
        ASSERT_NE(at, full_names.end()) << names[i];
        EXPECT_EQ(obs(static_cast<Eigen::Index>(i)), full_obs(at - full_names.begin())) << names[i];
      }
    }
  }
}

// Driving straight into a column with contacts not ending the episode: as printed (unseen)
// the parallax falls as the bow closes in and the column leaves the pairs' common view,
// while with too_near: saturate it reads each pair's largest angle from the apex on and into
// the column (checked up to its axis); away from it the two readings are the same.
TEST(AuvEnv, ATooNearObstacleReadsTheLargestParallaxOnlyUnderSaturate) {
  const ObstacleShape column = ObstacleShape::column(Vec3(2.0, 0.0, -4.0), 0.3, 3.0);
  const world::ScenarioParams water = open_water({{"C", column}}, 0.0);
  EnvParams unseen;
  unseen.terminate_on_collision = false;
  EnvParams saturate = unseen;
  saturate.cameras.too_near = vision::TooNear::saturate;
  AuvEnv a(VehicleConfig{}, water, channel::ChannelParams{}, unseen);
  AuvEnv b(VehicleConfig{}, water, channel::ChannelParams{}, saturate);
  Eigen::VectorXf obs_a(a.observation_size()), obs_b(b.observation_size());
  a.reset(1, obs_a);
  b.reset(1, obs_b);
  const vision::StereoRig rig(saturate.cameras);
  const double th = rig.too_near_parallax(vision::StereoPair::horizontal);
  int saturated = 0, dropped = 0;
  for (int k = 0; k < 120; ++k) {
    a.step_tau(Vec4(40, 0, 0, 0), obs_a);
    b.step_tau(Vec4(40, 0, 0, 0), obs_b);
    const Vec4 eta = b.simulator().state().eta;
    ASSERT_EQ(eta, a.simulator().state().eta);  // the reading does not steer
    const Vec3 rig_centre(eta(0) + rig.params().mount_x * std::cos(eta(3)),
                          eta(1) + rig.params().mount_x * std::sin(eta(3)), eta(2));
    const double gap = column.distance_to(rig_centre);
    const double ha = a.info().parallax_h_sum, hb = b.info().parallax_h_sum;
    if (gap < rig.near_limit(vision::StereoPair::horizontal) && eta(0) < column.center.x()) {
      ASSERT_EQ(hb, th) << "step " << k << ", gap " << gap;
      ++saturated;
      dropped += ha < 0.5 * th;
    } else if (gap > 0.3) {
      ASSERT_EQ(hb, ha) << "step " << k;
    }
  }
  EXPECT_GE(saturated, 5);  // the bow's approach and the steps inside the column
  EXPECT_GE(dropped, 3);    // where the printed reading has all but lost the column
}

TEST(AuvEnv, AnAvoidanceTermNeedsTheSensorItReads) {
  EnvParams p = with_suite(ObservationPreset::paper, false, false, true);
  p.reward.avoidance = reward::AvoidanceMode::parallax_hv;
  std::string text = format_issues(validate(p));
  EXPECT_NE(text.find("reward.avoidance: parallax_hv needs env.sensors.cameras_h and cameras_v"),
            std::string::npos)
      << text;
  p = with_suite(ObservationPreset::general, true, false, false);
  p.reward.avoidance = reward::AvoidanceMode::sonar;
  text = format_issues(validate(p));
  EXPECT_NE(text.find("reward.avoidance: sonar needs env.sensors.sonar"), std::string::npos)
      << text;
  p.reward.avoidance = reward::AvoidanceMode::parallax_h;
  EXPECT_TRUE(validate(p).empty()) << format_issues(validate(p));
}

TEST(AuvEnv, TooNearSaturateNeedsTheGeometricCameras) {
  EnvParams p = small_cameras(CameraSource::rendered);
  p.cameras.too_near = vision::TooNear::saturate;
  const std::string text = format_issues(validate(p));
  EXPECT_NE(text.find("cameras.too_near: saturate needs cameras.source: geometric"),
            std::string::npos)
      << text;
  p.camera_source = CameraSource::geometric;
  EXPECT_TRUE(validate(p).empty()) << format_issues(validate(p));
}

TEST(AuvEnv, BadParametersAreRejectedWithPaths) {
  EnvParams p;
  p.cameras.intrinsics.f_px = -1;
  p.survey.points_per_buoy = 1;
  p.max_steps = 0;
  const Issues issues = validate(p);
  std::string all = format_issues(issues);
  EXPECT_NE(all.find("cameras.intrinsics.f_px"), std::string::npos) << all;
  EXPECT_NE(all.find("survey.points_per_buoy"), std::string::npos) << all;
  EXPECT_NE(all.find("env.max_steps"), std::string::npos) << all;
  EXPECT_THROW(make_env(p), ConfigError);
}

TEST(EpisodeLog, RowsFollowTheDocumentedLayout) {
  AuvEnv env = make_env();
  const RolloutResult r =
      rollout(env, 1, std::vector<Vec4>(5, Vec4(20, 0, 0, 0)), {"B1", "B2", "B3"});
  ASSERT_EQ(r.log.rows.size(), 6u);
  const Table& t = r.log;
  EXPECT_EQ(t.column("snr_true_B2"), t.column("snr_true_B1") + 1);
  ASSERT_GE(t.column("theta_h_C5"), 0);
  ASSERT_GE(t.column("clearance_S1"), 0);
  EXPECT_EQ(t.rows[0][t.column("tau_cmd_u")], 0.0);
  EXPECT_EQ(t.rows[3][t.column("tau_cmd_u")], 20.0);
  EXPECT_EQ(t.rows[5][t.column("k")], 5.0);
  for (const auto& row : t.rows) ASSERT_EQ(row.size(), t.header.size());
}

}  // namespace
}  // namespace auvplan::env
