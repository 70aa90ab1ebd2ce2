#pragma once
// Parameters of the simulated ("true") acoustic channel, eq. (2) of the paper:
//   SNR_dB(P_A, P_Bj) = K_dB - 10 k# log10(d) - A(d, f) - N0_dB + sigma_SH(P_A, j) + mu_MP,
// with d = max(||P_A - P_Bj||, min_range) in m, A(d, f) = (d / 1000) * alpha_Thorp(f) in dB,
// N0_dB a constant or the ambient-noise model, sigma_SH a spatially correlated Gaussian
// shadowing field per buoy and mu_MP per-measurement multipath fading. Defaults are the paper's
// Section IV-A numbers (theta* = [-50, 3.95], sigma_SH = 3.3419 dB, epsilon = -100 dB); see
// docs/MODEL.md, "Acoustic channel", for the readings behind each choice.

#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan::channel {

/// Frequency range (kHz) over which Thorp's absorption formula is used and accepted.
/// Below 0.1 kHz absorption is < 0.005 dB/km and the formula's 0.003 dB/km floor dominates;
/// above 1 MHz even its pure-water f^2 term is no longer a measured fit.
inline constexpr double kMinFrequencyKhz = 0.1;
inline constexpr double kMaxFrequencyKhz = 1000.0;

/// How the noise level N0_dB of eq. (2) is obtained.
enum class NoiseMode {
  constant,  ///< N0_dB = AcousticParams::noise_db
  ambient,   ///< Stojanovic (2007) / Coates ambient-noise PSD, times a bandwidth
};

std::string to_string(NoiseMode mode);
/// Parses "constant" or "ambient"; returns false on anything else and leaves `out` untouched.
bool parse_noise_mode(const std::string& text, NoiseMode& out);

/// Deterministic part of eq. (2): source term, spreading, absorption and noise.
/// In `constant` noise mode the defaults reproduce the paper's predictor exactly:
/// SNR = -50 - 39.5 log10(d) - A(d) + 100 ~= 50 - 39.5 log10(d) dB (A < 0.13 dB for d <= 20 m
/// at 25 kHz). In `ambient` mode N0 is in dB re 1 uPa^2 (per Hz times the bandwidth), so
/// source_level_db must then be a source level in dB re 1 uPa at 1 m for the SNR to make sense.
struct AcousticParams {
  double source_level_db = -50.0;    // K_dB#, dB; finite (paper theta*[0])
  double spreading_exponent = 3.95;  // k#, dimensionless; [0, 10] (paper theta*[1])
  double frequency_khz = 25.0;       // carrier f, kHz; [0.1, 1000] (Thorp range)
  NoiseMode noise_mode = NoiseMode::constant;
  double noise_db = -100.0;         // N0_dB in constant mode, dB; finite (paper epsilon)
  double shipping_activity = 0.5;   // s in ambient mode, dimensionless; [0, 1]
  double wind_speed = 0.0;          // w in ambient mode, m/s; [0, 100]
  double noise_bandwidth_hz = 1.0;  // ambient mode: in-band noise = PSD * B, Hz; (0, 1e7]; 1 = PSD
  double min_range = 0.1;           // range clamp d >= min_range, m; (0, 100]
};

/// Spatially correlated log-normal shadowing sigma_SH(P_A, j) of eq. (2): one independent
/// zero-mean Gaussian field per buoy with covariance sigma_db^2 exp(-||x - x'|| / L).
struct ShadowingParams {
  double sigma_db = 3.3419;         // standard deviation, dB; [0, 50] (paper sigma_SH)
  double correlation_length = 2.0;  // L, m; (0, 1e4]
  int num_features = 256;           // random Fourier features per field; [16, 8192]
};

/// Everything the simulated channel needs besides the buoy positions and the seed.
struct ChannelParams {
  AcousticParams acoustic;
  ShadowingParams shadowing;
  double multipath_sigma_db = 1.0;  // std of mu_MP per measurement, dB; [0, 50]
};

/// Collects every problem in `params`; paths are `prefix.field`, e.g.
/// "channel.acoustic.frequency_khz: must be in [0.1, 1000] kHz, got 5000".
Issues validate(const AcousticParams& params, const std::string& prefix = "channel.acoustic");
Issues validate(const ShadowingParams& params, const std::string& prefix = "channel.shadowing");
Issues validate(const ChannelParams& params, const std::string& prefix = "channel");

}  // namespace auvplan::channel
