#pragma once
// The environment of the paper: the simulator plus what the vehicle perceives
// (binocular parallax (8)-(18), a forward sonar, the SNR predictor (3)-(5) fed
// by measurements of the true channel (2)) and the reward (20). Implements
// rl::Env, so any trainer in rl can learn on it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/channel/predictor_params.hpp"
#include "auvplan/core/byte_codec.hpp"
#include "auvplan/env/episode_schema.hpp"
#include "auvplan/env/simulator.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/perception/shape_fit.hpp"
#include "auvplan/reward/reward.hpp"
#include "auvplan/rl/env.hpp"
#include "auvplan/vision/parallax.hpp"
#include "auvplan/vision/sonar.hpp"
#include "auvplan/vision/stereo_rig.hpp"
#include "auvplan/world/surface_grid.hpp"

namespace auvplan {
class WorkerPool;
}

namespace auvplan::env {

/// Upper bound of survey.points_per_buoy: the predictor's GLS fit holds an n x n
/// covariance per buoy, 32 MB at n = 2000.
inline constexpr int kMaxSurveyPoints = 2000;

/// What the policy sees. `paper`: s(k) = {X(k), theta_H, theta_V, SNR_max} of
/// Section III-B (11 entries), tied to one scenario's frame. `general`: body-frame
/// quantities that transfer between scenarios (13 entries).
enum class ObservationPreset { paper, general };
std::string to_string(ObservationPreset p);
bool parse_observation_preset(const std::string& s, ObservationPreset& out);
/// The sensors a vehicle carries: a method observes only these (env.sensors).
struct SensorSuite {
  bool cameras_h = true;  // the horizontal stereo pair A/B: theta_H, eq. (13)-(15)
  bool cameras_v = true;  // the vertical stereo pair C/D: theta_V, eq. (16)-(17)
  // The forward sonar's range. Unset: the preset's own suite (general has it, paper not).
  std::optional<bool> sonar;
};

/// Where the cameras' parallax comes from (cameras.source). `geometric`: the obstacles'
/// surface points projected through the rig (eqs. (8)-(17), vision/parallax.hpp).
/// `rendered`: the four cameras' pictures rendered each step (perception/render.hpp) and the
/// detector and matcher run on them alone (perception/detect.hpp): what a real vehicle's
/// cameras give, with its misses, false detections and errors. About 3 ms per step at
/// 320 x 240 on one thread, 1.6 ms with cameras.threads: 2 on two cores
/// (docs/perception/README.md), and it allocates per step (OpenCV).
enum class CameraSource { geometric, rendered };
std::string to_string(CameraSource s);
bool parse_camera_source(const std::string& s, CameraSource& out);

struct EnvParams;
/// Whether the vehicle carries the sonar (SensorSuite::sonar, else the preset's default).
bool has_sonar(const EnvParams& p) noexcept;
/// Entries of the observation vector. paper: x, y, z, psi, u, v, w, r, then theta_h_sum
/// (cameras_h), theta_v_sum (cameras_v), sonar_range_rel (sonar), snr_max_rel: 11 with
/// the default suite. general: the target in the body frame (3), u, v, w, r, theta_h
/// left/right (cameras_h), theta_v up/down (cameras_v), sonar_range_rel (sonar),
/// snr_max_rel, one per proximity sector: 13 plus the ring with the default suite.
int observation_size(const EnvParams& p) noexcept;
/// The names of those entries, in order (what AuvEnv::observation_names returns).
std::vector<std::string> observation_names(const EnvParams& p);

/// How the vehicle learns the channel during an episode.
struct SurveyParams {
  int points_per_buoy = 20;  // measurements per buoy at reset, in [2, kMaxSurveyPoints]
  double radius = 2.0;       // m, > 0: survey points uniform in a disc this wide around the start
  int sample_every = 10;     // steps between measurements along the path, >= 1
  bool fit_hyperparameters = false;  // ML-fit (s, L, m) on the survey at reset (slower reset)
};

/// Everything of a config file that the environment needs besides the vehicle and scenario.
struct EnvParams {
  int max_steps = 800;  // k_m of Algorithm 1, >= 1
  ObservationPreset observation = ObservationPreset::paper;
  SensorSuite sensors;  // what the observation holds besides the vehicle's own state
  Vec4 tau_max =
      Vec4(80.0, 80.0, 80.0, 40.0);  // N, N, N, N m: actions are tau in [-tau_max, tau_max], > 0
  bool terminate_on_collision = true;
  bool terminate_out_of_bounds = true;
  // s, >= 0; general preset only. 0: the four sector parallaxes are this step's
  // readings. > 0: each is the larger of this step's reading and the remembered one
  // decayed by exp(-dt / parallax_hold_s), so an obstacle that slips out of the
  // cameras' window beside the vehicle is not forgotten at once (docs/MODEL.md).
  double parallax_hold_s = 0.0;
  // General preset only: a ring of proximity_sectors range cones around the vehicle
  // (0 = none, else >= 3): sector k looks along yaw psi + 2 pi k / N (0 ahead,
  // counter-clockwise, so N/4 is port), half-angle pi / N, and reads the range from
  // the vehicle centre to the nearest obstacle in its cone, up to proximity_range.
  // The cameras only look ahead; this is what sees an obstacle beside or behind.
  int proximity_sectors = 0;
  double proximity_range = 3.0;  // m, > 0
  vision::StereoRigParams cameras;
  CameraSource camera_source = CameraSource::geometric;  // cameras.source
  // cameras.detector and cameras.match: how the rendered source finds obstacles in its
  // pictures and pairs them (used only with cameras.source: rendered). The rig is
  // rectified by construction, so `match.rectified` stays true.
  perception::DetectorParams detector;
  perception::MatchParams match;
  // cameras.parallax_model and cameras.shape_fit (rendered only): what each match's eq. (17)
  // is taken over, the matcher's points (the default) or the shape fitted to its blobs.
  perception::ParallaxModel parallax_model = perception::ParallaxModel::points;
  perception::ShapeFitParams shape_fit;
  // cameras.threads, 1 or 2 (rendered only): with 2, the vertical pair's pictures are
  // rendered and measured on a second thread beside the horizontal pair's. The same
  // observations bit for bit either way (each picture's noise draw is made in one order).
  int camera_threads = 1;
  vision::SonarParams sonar;
  world::SurfaceGridParams surface;
  channel::PredictorParams predictor;
  SurveyParams survey;
  reward::RewardParams reward;
};

Issues validate(const EnvParams& p);

/// Everything the environment measured at the current step, for logs and metrics.
struct StepInfo {
  int step = 0;
  reward::RewardBreakdown reward;
  EpisodeEnd end = EpisodeEnd::running;
  double snr_max_db = 0.0;  // predicted SNR_max, eq. (3) maximised over buoys
  int snr_max_buoy = -1;
  std::vector<double> snr_pred_db;  // per buoy, predicted (eq. (3))
  std::vector<double> snr_true_db;  // per buoy, the true channel's mean (eq. (2) without multipath)
  std::vector<vision::ObstacleParallax> parallax;  // per obstacle (zeros when out of range)
  double parallax_h_sum = 0.0;                     // sum over obstacles in range, eq. (18)
  double parallax_v_sum = 0.0;
  Vec4 parallax_sectors =
      Vec4::Zero();  // this step's max over obstacles: h left, h right, v up, v down
  Vec4 parallax_held =
      Vec4::Zero();  // what the general observation sees (= sectors without a hold)
  vision::SonarReading sonar;
  std::vector<double> proximity;    // m, per proximity sector, proximity_range when nothing is near
  double distance_to_target = 0.0;  // m
  double nearest_buoy_distance = 0.0;  // m
};

class AuvEnv final : public rl::Env {
 public:
  /// Builds every model; throws ConfigError naming each invalid field.
  /// `channel` describes the true channel of eq. (2) for this scenario, `water` what the
  /// rendered cameras see through (used only with cameras.source: rendered).
  AuvEnv(const VehicleConfig& vehicle, const world::ScenarioParams& scenario,
         const channel::ChannelParams& channel, const EnvParams& params,
         const perception::WaterParams& water = {});
  ~AuvEnv() override;

  // rl::Env
  int observation_size() const noexcept override;
  int action_size() const noexcept override { return 4; }
  Eigen::VectorXd action_low() const override { return -params_.tau_max; }
  Eigen::VectorXd action_high() const override { return params_.tau_max; }
  std::vector<std::string> observation_names() const override;
  /// New episode: channel shadowing drawn from `seed`, vehicle at the scenario start,
  /// survey measured and the predictor fitted.
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) override;
  rl::StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>& action,
                       Eigen::Ref<Eigen::VectorXf> next_obs) noexcept override;
  bool supports_state_io() const noexcept override { return true; }
  void save_state(ByteWriter& os) const override;
  void load_state(ByteReader& is) override;

  /// The same step with a double-precision wrench (open-loop simulation).
  rl::StepOutcome step_tau(const Vec4& tau, Eigen::Ref<Eigen::VectorXf> next_obs) noexcept;

  const StepInfo& info() const noexcept { return info_; }
  const Simulator& simulator() const noexcept { return sim_; }
  const channel::Channel& channel() const noexcept { return *channel_; }
  const channel::MultiBuoyPredictor& predictor() const noexcept { return *predictor_; }
  const EnvParams& params() const noexcept { return params_; }
  const vision::StereoRig& rig() const noexcept { return rig_; }
  /// Surface points of obstacle i (3 x N), the cameras' view of it.
  const Eigen::Matrix3Xd& surface(std::size_t i) const { return surfaces_[i]; }
  std::uint64_t episode_seed() const noexcept { return seed_; }

 private:
  void sense() noexcept;
  void measure_along_path() noexcept;
  void hold_parallax(bool new_episode) noexcept;
  void sense_proximity(const Vec4& eta, std::size_t n_in_range) noexcept;
  void sense_cameras_geometric(const Vec4& eta, std::size_t n_in_range) noexcept;
  void sense_cameras_rendered(const Vec4& eta) noexcept;
  // One pair's matches into (18)'s sum and the sectors, as the rendered source counts them.
  void add_matches(vision::StereoPair pair, const perception::PairMeasurement& m) noexcept;
  void write_observation(Eigen::Ref<Eigen::VectorXf> obs) const noexcept;
  rl::StepOutcome finish_step(Eigen::Ref<Eigen::VectorXf> next_obs) noexcept;
  void rebuild_predictor(std::uint64_t seed);

  EnvParams params_;
  channel::ChannelParams channel_params_;
  Simulator sim_;
  vision::StereoRig rig_;
  vision::Sonar sonar_;
  std::vector<Eigen::Matrix3Xd> surfaces_;
  std::vector<ObstacleShape> shapes_;
  std::unique_ptr<channel::Channel> channel_;
  std::unique_ptr<channel::MultiBuoyPredictor> predictor_;
  std::vector<channel::SnrMeasurement> measurements_;  // survey then path samples, in order
  int survey_size_ = 0;
  vision::ParallaxWorkspace parallax_ws_;
  std::vector<std::size_t> in_range_;
  Rng multipath_rng_;
  std::unique_ptr<perception::Renderer> renderer_;  // cameras.source: rendered only
  std::unique_ptr<WorkerPool> pair_threads_;        // cameras.threads: 2 with both pairs
  std::array<perception::RenderedView, 4> views_;   // A, B, C, D, reused each step
  std::array<perception::PairMeasurement, 2> pair_measurements_;  // horizontal, vertical
  std::vector<double> values_;  // add_matches: each match's counted parallax, rad
  std::uint64_t seed_ = 0;
  StepInfo info_;
};

}  // namespace auvplan::env
