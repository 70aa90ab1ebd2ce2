#pragma once
// The reward of eq. (20), one function per term, and its breakdown.
//   R = -K1 ||X - X_target|| - K2 sum_k (theta_H,k + theta_V,k) - K3 r_snr
// with r_snr = 1 / 10^(SNR_max / 10) when SNR_max < SNR_th, else 0 (eq. (19); measured
// against SNR_th instead of 0 dB under SnrReference::threshold).
// Terms are reported as the signed contributions they make to R.

#include <algorithm>
#include <string>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::reward {

/// What ||X - X_target|| measures. The paper's (7) takes the whole state
/// X = [eta, v] against [x_g, y_g, z_g, 0, 0, 0, 0, 0]: it also asks the vehicle
/// to arrive at rest with zero yaw. `position` keeps only the 3-D position error.
enum class TrackingMode { state, position };
/// Where the avoidance term comes from: both stereo pairs (the paper), the
/// horizontal pair only (Fig. 11's comparison), or a sonar range (Fig. 10's).
enum class AvoidanceMode { parallax_hv, parallax_h, sonar, off };
/// Where the communication term comes from: the SNR predictor (the paper), a
/// disk model (connected iff within `disk_range` of a buoy), or nothing (K3 = 0).
enum class CommMode { predictor, disk, off };
/// The unit the parallax angles of (18) enter the reward in. The paper's formulas are
/// unit-free and it reports its angles in degrees (Fig. 16); in radians K2 (18) is about
/// 1/3000 of the tracking term on the paper scenario (docs/MODEL.md, "Reward terms").
enum class AngleUnit { radians, degrees };
/// What the SNR of (19) is measured against. `absolute` is (19) as printed: -1 / SNR_max as a
/// linear power ratio, so a lost link costs 10^(-SNR_th/10) per step at the threshold, a
/// figure set by the modem's SNR_th, which the paper does not print (0.003 at our 25 dB).
/// `threshold` (ours) measures the shortfall against the modem's need, -10^((SNR_th -
/// SNR_max)/10): -1 per step at the threshold for every modem, ten times that per 10 dB
/// below, so that K3 alone prices a lost link (docs/MODEL.md, "Which reading of (19)").
enum class SnrReference { absolute, threshold };

std::string to_string(TrackingMode m);
std::string to_string(AvoidanceMode m);
std::string to_string(CommMode m);
std::string to_string(AngleUnit u);
std::string to_string(SnrReference r);
bool parse_tracking_mode(const std::string& s, TrackingMode& out);
bool parse_avoidance_mode(const std::string& s, AvoidanceMode& out);
bool parse_comm_mode(const std::string& s, CommMode& out);
bool parse_angle_unit(const std::string& s, AngleUnit& out);
bool parse_snr_reference(const std::string& s, SnrReference& out);

struct RewardParams {
  double k1 = 0.7;                 // tracking weight K1, >= 0 (Fig. 12's cases use 0.6 and 0.7)
  double k2 = 0.01;                // avoidance weight K2, >= 0
  double k3 = 10.0;                // communication weight K3, >= 0 (Fig. 12: 26, 10, 0)
  double snr_threshold_db = 25.0;  // SNR_th, dB (the paper does not print it; docs/MODEL.md)
  TrackingMode tracking = TrackingMode::state;
  AvoidanceMode avoidance = AvoidanceMode::parallax_hv;
  CommMode comm = CommMode::predictor;
  AngleUnit angle_unit = AngleUnit::radians;  // of (18), and of the sonar term that stands in
  SnrReference snr_reference = SnrReference::absolute;  // of (19) and of the disk model
  double disk_range = 4.3;   // m, > 0: disk model's connection radius (SNR_th's range at defaults)
  double sonar_scale = 0.3;  // m, > 0: sonar term is -K2 * sonar_scale / range, so that it
                             // matches a parallax of baseline sonar_scale at the same range
  double collision_penalty = 50.0;  // >= 0, paid once when an episode ends in a collision
  double bounds_penalty = 50.0;     // >= 0, paid once when the vehicle leaves the workspace
  double goal_bonus = 0.0;          // >= 0, paid once when the target is reached
};

Issues validate(const RewardParams& p);

/// What the environment measured at one step; the reward needs nothing else.
struct RewardInputs {
  Vec8 state_error = Vec8::Zero();     // X - X_target: position, wrapped yaw, body velocities
  double parallax_h_sum = 0.0;         // sum over obstacles in range of theta_H,k (rad), eq. (18)
  double parallax_v_sum = 0.0;         // sum over obstacles in range of theta_V,k (rad)
  double sonar_range = 0.0;            // m, +inf when the sonar sees nothing
  double snr_max_db = 0.0;             // predicted SNR_max over buoys, dB, eq. (3)
  double nearest_buoy_distance = 0.0;  // m, for the disk model
  bool collided = false;
  bool left_bounds = false;
  bool reached_target = false;
};

/// Each term's signed contribution to R; total is their sum.
struct RewardBreakdown {
  double track = 0.0;
  double avoid = 0.0;
  double comm = 0.0;
  double terminal = 0.0;
  double total = 0.0;
};

/// -||X - X_target|| under the chosen norm, eq. (7).
double tracking_term(const RewardParams& p, const Vec8& state_error) noexcept;
/// -(sum of parallaxes) for the chosen sensor, eq. (18), in angle_unit; the sonar variant
/// is -sonar_scale / range (0 when nothing is seen), the parallax of a baseline
/// sonar_scale at that range in the small-angle limit, in the same unit.
double avoidance_term(const RewardParams& p, const RewardInputs& in) noexcept;
/// r_snr of eq. (19) (predictor), the disk model's 0 / -10^(-SNR_th/10), or 0; under
/// SnrReference::threshold both with SNR_th subtracted from the exponent's SNR (the disk
/// model's lost link then costs 1).
double comm_term(const RewardParams& p, const RewardInputs& in) noexcept;
/// -penalties + bonus for how the episode ended (our addition: the paper's
/// reward is all negative, so without a collision penalty ending early pays).
double terminal_term(const RewardParams& p, const RewardInputs& in) noexcept;

/// Eq. (20) plus the terminal term.
RewardBreakdown compute_reward(const RewardParams& p, const RewardInputs& in) noexcept;

}  // namespace auvplan::reward
