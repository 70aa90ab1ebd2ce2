#include "auvplan/env/auv_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/core/worker_pool.hpp"
#include "auvplan/perception/detect.hpp"

namespace auvplan::env {

std::string to_string(ObservationPreset p) {
  return p == ObservationPreset::paper ? "paper" : "general";
}

std::string to_string(CameraSource s) {
  return s == CameraSource::geometric ? "geometric" : "rendered";
}

bool parse_camera_source(const std::string& s, CameraSource& out) {
  for (const CameraSource c : {CameraSource::geometric, CameraSource::rendered})
    if (s == to_string(c)) {
      out = c;
      return true;
    }
  return false;
}

bool parse_observation_preset(const std::string& s, ObservationPreset& out) {
  if (s == "paper")
    out = ObservationPreset::paper;
  else if (s == "general")
    out = ObservationPreset::general;
  else
    return false;
  return true;
}

namespace {

// The rendered cameras' noise stream: picture noise of step k comes from
// Rng::derived(episode seed ^ kPictureStream, k), so a step's pictures need no saved state.
constexpr std::uint64_t kPictureStream = 0x7069637475726573ULL;

/// True when a match's nearest located point (MatchedObstacle::nearest_rig) is where the
/// geometric cameras would count it: within Upsilon of the rig (they test surface points) and
/// within the sensing range of the vehicle's position (World::in_range tests the obstacle's
/// surface distance).
bool in_camera_range(const vision::StereoRig& rig, double sensing_range,
                     const perception::MatchedObstacle& m,
                     perception::ParallaxModel model) noexcept {
  if (!perception::within_visible_distance(rig, m, model)) return false;
  return (perception::nearest_located(m, model) + Vec3(rig.params().mount_x, 0.0, 0.0)).norm() <=
         sensing_range;
}

// Scales that bring each observation entry to order one before the trainer's
// own running normalisation takes over.
constexpr double kParallaxScale = 1.0;    // rad
constexpr double kSnrOffsetScale = 10.0;  // dB

template <int N>
Eigen::Matrix<double, N, 1> read_vec(ByteReader& in, const char* field) {
  Eigen::Matrix<double, N, 1> v;
  in.values(v, field);
  return v;
}

// Bounds a checkpointed measurement history (survey plus along-path samples) before
// it is allocated: far above any episode's (points_per_buoy x buoys + k_m / sample_every).
constexpr std::size_t kMaxStoredMeasurements = std::size_t{1} << 22;

// The record keeps the layout of Rng::Snapshot as a struct: its 7 padding bytes after
// the flag are written as zeros and skipped on reading.
constexpr std::size_t kRngPadding = 7;

void write_padded_rng(ByteWriter& out, const Rng& rng) {
  out.rng(rng);
  const char zeros[kRngPadding] = {};
  out.raw(zeros, sizeof zeros);
}

Rng::Snapshot read_padded_rng(ByteReader& in) {
  const Rng::Snapshot snap = in.rng("rng");
  char padding[kRngPadding];
  in.raw(padding, sizeof padding, "rng");
  return snap;
}

// A reward term may only use what the vehicle measures.
void check_reward_sensors(const EnvParams& p, Issues& issues) {
  const SensorSuite& suite = p.sensors;
  std::string missing;
  switch (p.reward.avoidance) {
    case reward::AvoidanceMode::parallax_hv:
      if (!suite.cameras_h || !suite.cameras_v) missing = "env.sensors.cameras_h and cameras_v";
      break;
    case reward::AvoidanceMode::parallax_h:
      if (!suite.cameras_h) missing = "env.sensors.cameras_h";
      break;
    case reward::AvoidanceMode::sonar:
      if (!has_sonar(p)) missing = "env.sensors.sonar";
      break;
    case reward::AvoidanceMode::off:
      break;
  }
  if (!missing.empty())
    issues.push_back({"reward.avoidance", reward::to_string(p.reward.avoidance) + " needs " +
                                              missing +
                                              ", which this vehicle lacks; add the "
                                              "sensor or choose another avoidance"});
  if (p.parallax_hold_s > 0.0 && !suite.cameras_h && !suite.cameras_v)
    issues.push_back({"env.parallax_hold_s",
                      "holds camera parallax, but env.sensors has no "
                      "cameras; set it to 0"});
}

}  // namespace

Issues validate(const EnvParams& p) {
  Issues issues;
  IssueSink s(issues, "env");
  if (p.max_steps < 1) s.add("max_steps", "must be >= 1, got " + std::to_string(p.max_steps));
  for (int i = 0; i < 4; ++i) s.positive("tau_max[" + std::to_string(i) + "]", p.tau_max(i));
  IssueSink sv(issues, "survey");
  if (p.survey.points_per_buoy < 2 || p.survey.points_per_buoy > kMaxSurveyPoints)
    sv.add("points_per_buoy", "must be in [2, " + std::to_string(kMaxSurveyPoints) +
                                  "] (theta needs two ranges; the fit holds an n x n matrix per "
                                  "buoy), got " +
                                  std::to_string(p.survey.points_per_buoy));
  sv.positive("radius", p.survey.radius);
  s.non_negative("parallax_hold_s", p.parallax_hold_s);
  if (p.parallax_hold_s > 0.0 && p.observation != ObservationPreset::general)
    s.add("parallax_hold_s",
          "applies to the general observation only (the paper preset has no sector readings); "
          "set env.observation: general or parallax_hold_s: 0");
  if (p.proximity_sectors != 0 && (p.proximity_sectors < 3 || p.proximity_sectors > 64))
    s.add("proximity_sectors",
          "must be 0 (off) or 3..64 (a cone of half-angle pi/N is < pi/2 only for N >= 3), got " +
              std::to_string(p.proximity_sectors));
  if (p.proximity_sectors != 0 && p.observation != ObservationPreset::general)
    s.add("proximity_sectors",
          "applies to the general observation only; set env.observation: general or "
          "proximity_sectors: 0");
  s.positive("proximity_range", p.proximity_range);
  if (p.camera_threads < 1 || p.camera_threads > 2)
    issues.push_back({"cameras.threads", "must be 1 or 2 (one thread per stereo pair), got " +
                                             std::to_string(p.camera_threads)});
  if (p.cameras.too_near == vision::TooNear::saturate && p.camera_source != CameraSource::geometric)
    issues.push_back({"cameras.too_near",
                      "saturate needs cameras.source: geometric (a picture does not tell an "
                      "obstacle too near to see from none); set too_near: unseen"});
  if (p.survey.sample_every < 1)
    sv.add("sample_every", "must be >= 1, got " + std::to_string(p.survey.sample_every));
  const IssueSink sections(issues);  // these are top-level sections of a config file
  sections.include("cameras", vision::validate(p.cameras));
  sections.include("cameras.detector", perception::validate(p.detector));
  sections.include("cameras.shape_fit", perception::validate(p.shape_fit));
  sections.include("cameras.match", perception::validate(p.match));
  if (!p.match.rectified)
    issues.push_back({"cameras.match.rectified",
                      "must be true: the rig's pairs share their axes, so they are rectified"});
  sections.include("sonar", vision::validate(p.sonar));
  sections.include("surface_grid", world::validate(p.surface));
  sections.include("predictor", channel::validate(p.predictor, ""));
  append(issues, reward::validate(p.reward));  // keyed "reward." already
  check_reward_sensors(p, issues);
  return issues;
}

AuvEnv::AuvEnv(const VehicleConfig& vehicle, const world::ScenarioParams& scenario,
               const channel::ChannelParams& channel, const EnvParams& params,
               const perception::WaterParams& water)
    : params_(params),
      channel_params_(channel),
      sim_(vehicle, scenario),
      rig_(params.cameras),
      sonar_(params.sonar) {
  const Issues issues = validate(params);
  if (!issues.empty()) throw ConfigError(format_issues(issues));
  const Issues ci = channel::validate(channel);
  if (!ci.empty()) throw ConfigError(format_issues(ci));
  const auto& obstacles = sim_.scenario().obstacles;
  surfaces_ = world::surface_points(obstacles, params.surface);
  for (const auto& o : obstacles) shapes_.push_back(o.shape);
  in_range_.resize(obstacles.size());
  const std::size_t nb = sim_.scenario().buoys.size();
  info_.snr_pred_db.assign(nb, 0.0);
  info_.snr_true_db.assign(nb, 0.0);
  info_.parallax.assign(obstacles.size(), vision::ObstacleParallax{});
  info_.proximity.assign(static_cast<std::size_t>(params.proximity_sectors),
                         params.proximity_range);
  if (params.camera_source == CameraSource::rendered) {
    renderer_ = std::make_unique<perception::Renderer>(rig_, water);
    if (params.camera_threads > 1 && params.sensors.cameras_h && params.sensors.cameras_v)
      pair_threads_ = std::make_unique<WorkerPool>(2);
  }
  Eigen::VectorXf obs(observation_size());
  reset(0, obs);
}

AuvEnv::~AuvEnv() = default;

bool has_sonar(const EnvParams& p) noexcept {
  return p.sensors.sonar.value_or(p.observation == ObservationPreset::general);
}

int observation_size(const EnvParams& p) noexcept {
  const SensorSuite& s = p.sensors;
  // Per camera pair: one parallax sum (paper) or two sectors (general).
  const int per_pair = p.observation == ObservationPreset::paper ? 1 : 2;
  const int sensed = per_pair * (int{s.cameras_h} + int{s.cameras_v}) + int{has_sonar(p)};
  if (p.observation == ObservationPreset::paper) return 8 + sensed + 1;
  return 7 + sensed + 1 + p.proximity_sectors;
}

int AuvEnv::observation_size() const noexcept { return env::observation_size(params_); }

std::vector<std::string> observation_names(const EnvParams& p) {
  const SensorSuite& suite = p.sensors;
  const bool paper = p.observation == ObservationPreset::paper;
  std::vector<std::string> names;
  if (paper)
    names = {"x", "y", "z", "psi", "u", "v", "w", "r"};
  else
    names = {"target_dx_body", "target_dy_body", "target_dz", "u", "v", "w", "r"};
  auto add = [&](bool present, std::initializer_list<const char*> entries) {
    if (present) names.insert(names.end(), entries.begin(), entries.end());
  };
  if (paper) {
    add(suite.cameras_h, {"theta_h_sum"});
    add(suite.cameras_v, {"theta_v_sum"});
  } else {
    add(suite.cameras_h, {"theta_h_left", "theta_h_right"});
    add(suite.cameras_v, {"theta_v_up", "theta_v_down"});
  }
  add(has_sonar(p), {"sonar_range_rel"});
  names.push_back("snr_max_rel");
  for (int k = 0; k < p.proximity_sectors; ++k)
    names.push_back("proximity_" + std::to_string(k) + "_rel");
  return names;
}

std::vector<std::string> AuvEnv::observation_names() const {
  return env::observation_names(params_);
}

void AuvEnv::rebuild_predictor(std::uint64_t seed) {
  const auto& s = sim_.scenario();
  channel_ = std::make_unique<channel::Channel>(channel_params_, s.buoys,
                                                Rng::derived(seed, 1).next_u64());
  // Room for every path sample of an episode up to a cap; a longer episode grows
  // the predictor's storage (one allocation per doubling) instead of reserving gigabytes.
  const int path_samples = std::min(params_.max_steps / params_.survey.sample_every + 2, 2048);
  predictor_ = std::make_unique<channel::MultiBuoyPredictor>(
      params_.predictor, s.buoys, params_.survey.points_per_buoy + path_samples);
  measurements_.clear();
  measurements_.reserve(
      static_cast<std::size_t>((params_.survey.points_per_buoy + path_samples) * s.buoys.size()));
}

void AuvEnv::reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) {
  seed_ = seed;
  multipath_rng_ = Rng::derived(seed, 2);
  rebuild_predictor(seed);
  sim_.reset();
  // The survey: measurements around the start before the episode begins.
  Rng survey_rng = Rng::derived(seed, 3);
  const Vec3 start = sim_.state().eta.head<3>();
  const int nb = static_cast<int>(sim_.scenario().buoys.size());
  for (int k = 0; k < params_.survey.points_per_buoy; ++k) {
    const double r = params_.survey.radius * std::sqrt(survey_rng.uniform());
    const double a = survey_rng.uniform(-kPi, kPi);
    const Vec3 p = start + Vec3(r * std::cos(a), r * std::sin(a), 0.0);
    for (int j = 0; j < nb; ++j)
      measurements_.push_back({j, p, channel_->true_snr_db(p, j, &multipath_rng_)});
  }
  survey_size_ = static_cast<int>(measurements_.size());
  predictor_->fit(measurements_);
  if (params_.survey.fit_hyperparameters) predictor_->fit_hyperparameters();
  info_.end = EpisodeEnd::running;
  sense();
  info_.reward = {};
  hold_parallax(true);
  write_observation(obs);
}

void AuvEnv::sense_proximity(const Vec4& eta, std::size_t n_in_range) noexcept {
  const int n = params_.proximity_sectors;
  if (n == 0) return;
  // The first n_in_range entries of in_range_ are the obstacles within the world's
  // sensing range; nothing farther can be nearer than proximity_range unless that is longer.
  const bool all = params_.proximity_range > sim_.scenario().sensing_range;
  const std::size_t count = all ? shapes_.size() : n_in_range;
  const double half_angle = kPi / n;
  const Vec3 apex = eta.head<3>();
  for (int k = 0; k < n; ++k) {
    const double axis = eta(3) + 2.0 * kPi * k / n;
    double range = params_.proximity_range;
    for (std::size_t j = 0; j < count; ++j)
      range = std::min(range,
                       vision::cone_range(shapes_[all ? j : in_range_[j]], apex, axis, half_angle));
    info_.proximity[static_cast<std::size_t>(k)] = range;
  }
}

void AuvEnv::hold_parallax(bool new_episode) noexcept {
  if (new_episode || params_.parallax_hold_s <= 0.0) {
    info_.parallax_held = info_.parallax_sectors;
    return;
  }
  const double decay = std::exp(-sim_.dt() / params_.parallax_hold_s);
  info_.parallax_held = info_.parallax_sectors.cwiseMax(decay * info_.parallax_held);
}

void AuvEnv::measure_along_path() noexcept {
  if (sim_.steps() % params_.survey.sample_every != 0) return;
  const Vec3 p = sim_.state().eta.head<3>();
  const int nb = static_cast<int>(sim_.scenario().buoys.size());
  for (int j = 0; j < nb; ++j) {
    const channel::SnrMeasurement m{j, p, channel_->true_snr_db(p, j, &multipath_rng_)};
    predictor_->add_measurement(m);
    measurements_.push_back(m);
  }
}

void AuvEnv::sense_cameras_geometric(const Vec4& eta, std::size_t n_in_range) noexcept {
  // Parallax of each obstacle within sensing range (Definition 1's Omega_k).
  for (auto& px : info_.parallax) px = vision::ObstacleParallax{};
  info_.parallax_h_sum = info_.parallax_v_sum = 0.0;
  for (std::size_t k = 0; k < n_in_range; ++k) {
    const std::size_t i = in_range_[k];
    vision::compute_parallax(rig_, eta, surfaces_[i], parallax_ws_, info_.parallax[i]);
    if (params_.cameras.too_near == vision::TooNear::saturate)
      vision::apply_too_near(rig_, eta, shapes_[i], info_.parallax[i]);
    info_.parallax_h_sum += info_.parallax[i].theta_h;
    info_.parallax_v_sum += info_.parallax[i].theta_v;
  }
  Vec4& sec = info_.parallax_sectors;
  sec.setZero();
  for (const auto& px : info_.parallax)
    sec = sec.cwiseMax(Vec4(px.theta_h_left, px.theta_h_right, px.theta_v_up, px.theta_v_down));
}

void AuvEnv::sense_cameras_rendered(const Vec4& eta) noexcept {
  // The pictures alone: which obstacle a match shows is unknown, so the per-obstacle
  // parallax (episode logs) stays 0; (18)'s sums and the sectors come from the matches. A
  // match is on the port side when its two centres' mean column is left of the principal
  // point (image x is starboard), above when the mean row is above it. A picture shows
  // obstacles at any distance; what the geometric cameras count (surface points within
  // Upsilon of obstacles within the sensing range) the pictures can only tell by stereo
  // depth, so a match counts when its triangulated centre passes both tests.
  for (auto& px : info_.parallax) px = vision::ObstacleParallax{};
  info_.parallax_h_sum = info_.parallax_v_sum = 0.0;
  info_.parallax_sectors.setZero();
  // Each pair's pictures draw their noise from the Rng state one thread would have reached
  // (A, B, then C, D), so the pairs can be measured on two threads alike.
  const bool h = params_.sensors.cameras_h, v = params_.sensors.cameras_v;
  std::array<Rng, 2> noise;
  noise.fill(Rng::derived(seed_ ^ kPictureStream, static_cast<std::uint64_t>(sim_.steps())));
  if (h) {  // the vertical pair's pictures come after A's and B's
    renderer_->skip(noise[1]);
    renderer_->skip(noise[1]);
  }
  const vision::StereoPair pairs[] = {vision::StereoPair::horizontal, vision::StereoPair::vertical};
  const bool fits_shapes = params_.parallax_model == perception::ParallaxModel::shapes;
  const auto measure = [&](int job) {
    const std::size_t pair = static_cast<std::size_t>(job), first = 2 * pair;
    const vision::Camera cams[] = {vision::Camera::a, vision::Camera::b, vision::Camera::c,
                                   vision::Camera::d};
    for (std::size_t c = first; c < first + 2; ++c)
      renderer_->render(sim_.scenario(), eta, cams[c], noise[pair], views_[c]);
    pair_measurements_[pair] =
        perception::measure_pair(rig_, pairs[pair], views_[first].image, views_[first + 1].image,
                                 params_.detector, params_.match, fits_shapes);
  };
  if (pair_threads_) {
    pair_threads_->run(2, measure);
  } else {
    if (h) measure(0);
    if (v) measure(1);
  }
  if (fits_shapes) {
    if (!h) pair_measurements_[0] = {};
    if (!v) pair_measurements_[1] = {};
    perception::fit_shapes(rig_, pair_measurements_[0], pair_measurements_[1], params_.shape_fit);
  }
  if (h) add_matches(vision::StereoPair::horizontal, pair_measurements_[0]);
  if (v) add_matches(vision::StereoPair::vertical, pair_measurements_[1]);
}

void AuvEnv::add_matches(vision::StereoPair pair, const perception::PairMeasurement& m) noexcept {
  const vision::CameraIntrinsics& k = rig_.intrinsics();
  const perception::ParallaxModel model = params_.parallax_model;
  Vec4& sec = info_.parallax_sectors;
  values_.clear();
  for (const perception::MatchedObstacle& o : m.matches) {
    const double theta = in_camera_range(rig_, sim_.scenario().sensing_range, o, model)
                             ? perception::window_parallax(o, model)
                             : 0.0;
    values_.push_back(theta);
    const Vec2 centre = 0.5 * (m.first[static_cast<std::size_t>(o.first)].centre +
                               m.second[static_cast<std::size_t>(o.second)].centre);
    double& side = pair == vision::StereoPair::horizontal ? (centre.x() < k.cx ? sec(0) : sec(1))
                                                          : (centre.y() < k.cy ? sec(2) : sec(3));
    side = std::max(side, theta);
  }
  // Two blobs of one obstacle (a column's lid and wall) count once in (18).
  const double sum = perception::sum_per_obstacle(
      perception::same_obstacle_as(rig_, pair, m.matches, m.first, m.second), values_);
  (pair == vision::StereoPair::horizontal ? info_.parallax_h_sum : info_.parallax_v_sum) += sum;
}

void AuvEnv::sense() noexcept {
  const auto& st = sim_.state();
  const Vec3 p = st.eta.head<3>();
  const auto& scen = sim_.scenario();
  info_.step = sim_.steps();
  const std::size_t n_in = sim_.world().in_range(p, in_range_);
  if (renderer_)
    sense_cameras_rendered(st.eta);
  else
    sense_cameras_geometric(st.eta, n_in);
  info_.sonar = sonar_.measure(st.eta, shapes_);
  sense_proximity(st.eta, n_in);
  // Communication: predicted SNR per buoy (what the vehicle believes) and the truth.
  predictor_->predict_all(p, info_.snr_pred_db);
  info_.snr_max_db = -std::numeric_limits<double>::infinity();
  info_.nearest_buoy_distance = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < scen.buoys.size(); ++j) {
    info_.snr_true_db[j] = channel_->mean_snr_db(p, static_cast<int>(j));
    if (info_.snr_pred_db[j] > info_.snr_max_db) {
      info_.snr_max_db = info_.snr_pred_db[j];
      info_.snr_max_buoy = static_cast<int>(j);
    }
    info_.nearest_buoy_distance = std::min(info_.nearest_buoy_distance, (p - scen.buoys[j]).norm());
  }
  info_.distance_to_target = (p - scen.target.position).norm();
}

void AuvEnv::write_observation(Eigen::Ref<Eigen::VectorXf> obs) const noexcept {
  const auto& st = sim_.state();
  const SensorSuite& suite = params_.sensors;
  const bool paper = params_.observation == ObservationPreset::paper;
  // Entries in observation_names()'s order; a sensor the vehicle lacks writes nothing.
  Eigen::Index at = 0;
  auto put = [&](double v) { obs(at++) = static_cast<float>(v); };
  if (paper) {
    for (int i = 0; i < 4; ++i) put(st.eta(i));
  } else {
    // The target in the body frame, so the policy is translation and yaw invariant.
    const Vec3 d = sim_.scenario().target.position - st.eta.head<3>();
    const double c = std::cos(st.eta(3)), s = std::sin(st.eta(3));
    put(c * d.x() + s * d.y());
    put(-s * d.x() + c * d.y());
    put(d.z());
  }
  for (int i = 0; i < 4; ++i) put(st.nu(i));
  if (paper) {
    if (suite.cameras_h) put(info_.parallax_h_sum / kParallaxScale);
    if (suite.cameras_v) put(info_.parallax_v_sum / kParallaxScale);
  } else {
    // Per-sector parallax, so the policy knows which side is blocked.
    if (suite.cameras_h)
      put(info_.parallax_held(0) / kParallaxScale), put(info_.parallax_held(1) / kParallaxScale);
    if (suite.cameras_v)
      put(info_.parallax_held(2) / kParallaxScale), put(info_.parallax_held(3) / kParallaxScale);
  }
  if (has_sonar(params_)) put(info_.sonar.range / params_.sonar.max_range);
  put((info_.snr_max_db - params_.reward.snr_threshold_db) / kSnrOffsetScale);
  for (int k = 0; k < params_.proximity_sectors; ++k)
    put(info_.proximity[static_cast<std::size_t>(k)] / params_.proximity_range);
}

rl::StepOutcome AuvEnv::step(const Eigen::Ref<const Eigen::VectorXf>& action,
                             Eigen::Ref<Eigen::VectorXf> next_obs) noexcept {
  return step_tau(action.cast<double>().head<4>(), next_obs);
}

rl::StepOutcome AuvEnv::step_tau(const Vec4& tau, Eigen::Ref<Eigen::VectorXf> next_obs) noexcept {
  // Clamp to the action box: a policy's output is bounded, a CSV's need not be.
  const Vec4 clamped = tau.cwiseMax(-params_.tau_max).cwiseMin(params_.tau_max);
  const SimStep& s = sim_.step(clamped.allFinite() ? clamped : Vec4::Zero());
  if (!s.non_finite) measure_along_path();
  return finish_step(next_obs);
}

rl::StepOutcome AuvEnv::finish_step(Eigen::Ref<Eigen::VectorXf> next_obs) noexcept {
  const SimStep& s = sim_.last_step();
  rl::StepOutcome out;
  if (s.non_finite) {
    info_.end = EpisodeEnd::non_finite;
    out.non_finite = out.terminated = true;
    next_obs.setZero();
    return out;
  }
  sense();
  hold_parallax(false);
  const auto& scen = sim_.scenario();
  const bool reached = info_.distance_to_target <= scen.target.tolerance;
  const bool collided = s.collision && params_.terminate_on_collision;
  const bool left = s.out_of_bounds && params_.terminate_out_of_bounds;
  // Reward (20) on the state after the step, plus the terminal term.
  reward::RewardInputs in;
  const auto& st = sim_.state();
  in.state_error << st.eta.head<3>() - scen.target.position, wrap_angle(st.eta(3)), st.nu;
  in.parallax_h_sum = info_.parallax_h_sum;
  in.parallax_v_sum = info_.parallax_v_sum;
  in.sonar_range = info_.sonar.hit ? info_.sonar.range : std::numeric_limits<double>::infinity();
  in.snr_max_db = info_.snr_max_db;
  in.nearest_buoy_distance = info_.nearest_buoy_distance;
  in.collided = s.collision;
  in.left_bounds = s.out_of_bounds;
  in.reached_target = reached;
  info_.reward = reward::compute_reward(params_.reward, in);
  out.reward = info_.reward.total;
  if (collided)
    info_.end = EpisodeEnd::collision;
  else if (left)
    info_.end = EpisodeEnd::out_of_bounds;
  else if (reached)
    info_.end = EpisodeEnd::reached_target;
  else if (sim_.steps() >= params_.max_steps)
    info_.end = EpisodeEnd::step_limit;
  out.terminated = collided || left || reached;
  out.truncated = !out.terminated && info_.end == EpisodeEnd::step_limit;
  write_observation(next_obs);
  if (!next_obs.allFinite() || !std::isfinite(out.reward)) {
    info_.end = EpisodeEnd::non_finite;
    out.non_finite = out.terminated = true;
    out.truncated = false;
    next_obs.setZero();
    out.reward = 0.0;
  }
  return out;
}

void AuvEnv::save_state(ByteWriter& out) const {
  out.tag("AUVENV02");
  out.pod<std::uint64_t>(seed_);
  const auto& st = sim_.state();
  out.values(st.eta);
  out.values(st.nu);
  out.pod<std::int32_t>(sim_.steps());
  out.pod<std::int32_t>(survey_size_);
  out.pod<std::uint64_t>(measurements_.size());
  for (const auto& m : measurements_) {
    out.pod<std::int32_t>(m.buoy);
    out.values(m.pos);
    out.pod<double>(m.snr_db);
  }
  write_padded_rng(out, multipath_rng_);
  out.pod<std::int32_t>(static_cast<std::int32_t>(info_.end));
  out.values(info_.parallax_held);
}

void AuvEnv::load_state(ByteReader& in) {
  // AUVENV01 (before parallax_hold_s) lacks the held parallax; it was the current
  // reading then.
  const bool has_hold = in.one_of_tags({"AUVENV01", "AUVENV02"}) == 1;
  const auto seed = in.pod<std::uint64_t>("seed");
  dynamics::VehicleState st;
  st.eta = read_vec<4>(in, "eta");
  st.nu = read_vec<4>(in, "nu");
  const int steps = in.pod<std::int32_t>("steps");
  const int survey = in.pod<std::int32_t>("survey size");
  constexpr std::size_t kMeasurementBytes = 4 + 3 * 8 + 8;
  const std::size_t n =
      in.count<std::uint64_t>("measurement count", kMaxStoredMeasurements, kMeasurementBytes);
  std::vector<channel::SnrMeasurement> ms(n);
  for (auto& m : ms) {
    m.buoy = in.pod<std::int32_t>("buoy");
    m.pos = read_vec<3>(in, "position");
    m.snr_db = in.pod<double>("snr");
  }
  const Rng::Snapshot snap = read_padded_rng(in);
  const auto end_code = in.pod<std::int32_t>("end");
  if (end_code < 0 || end_code > static_cast<std::int32_t>(EpisodeEnd::non_finite))
    in.fail("episode end code " + std::to_string(end_code) + " is unknown; corrupt data");
  const Vec4 held = has_hold ? read_vec<4>(in, "held parallax") : Vec4::Zero();
  if (survey < 0 || static_cast<std::uint64_t>(survey) > n || steps < 0)
    in.fail("inconsistent survey size or step count");
  // Checked before anything changes: the predictor aborts on a buoy it does not have
  // (found by fuzz_checkpoint), and only finite measurements are ever stored.
  const int buoys = static_cast<int>(sim_.scenario().buoys.size());
  for (const channel::SnrMeasurement& m : ms) {
    if (m.buoy < 0 || m.buoy >= buoys)
      in.fail("measurement of buoy " + std::to_string(m.buoy) + ", the scenario has " +
              std::to_string(buoys) + "; corrupt data");
    if (!m.pos.allFinite() || !std::isfinite(m.snr_db))
      in.fail("a non-finite measurement; corrupt data");
  }
  // Replay the predictor's history in the order it happened, so its factorisation
  // is bit-identical to the one the saved run had.
  seed_ = seed;
  rebuild_predictor(seed);
  measurements_.assign(ms.begin(), ms.begin() + survey);
  survey_size_ = survey;
  predictor_->fit(measurements_);
  if (params_.survey.fit_hyperparameters) predictor_->fit_hyperparameters();
  for (std::size_t i = static_cast<std::size_t>(survey); i < ms.size(); ++i) {
    predictor_->add_measurement(ms[i]);
    measurements_.push_back(ms[i]);
  }
  multipath_rng_.restore(snap);
  sim_.restore(st, steps);
  sense();
  info_.parallax_held = has_hold ? held : info_.parallax_sectors;
  info_.end = static_cast<EpisodeEnd>(end_code);
}

}  // namespace auvplan::env
