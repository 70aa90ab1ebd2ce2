#pragma once
// Closed-form pieces of the acoustic link budget of eq. (2): spreading loss, Thorp absorption
// and the ambient-noise power spectral density. All functions are pure and noexcept; they do
// not validate (use validate(AcousticParams)) and are meant for frequencies in
// [kMinFrequencyKhz, kMaxFrequencyKhz].

#include "auvplan/channel/channel_params.hpp"

namespace auvplan::channel {

/// Thorp's absorption coefficient alpha(f) in dB/km, f in kHz:
///   0.11 f^2 / (1 + f^2) + 44 f^2 / (4100 + f^2) + 2.75e-4 f^2 + 0.003
/// (Thorp 1967 with the usual high-frequency extension; Stojanovic 2007, eq. (3)).
double thorp_absorption_db_per_km(double frequency_khz) noexcept;

/// Absorption loss A(d, f) = (d / 1000) * alpha(f) in dB over `range_m` metres. This is our
/// reading of the paper's "10 d log10 alpha(f)" term: alpha in dB/km applied over d in km.
double absorption_loss_db(double range_m, double frequency_khz) noexcept;

/// Spreading loss 10 k log10(d) in dB for range d (m, > 0) and spreading exponent k.
double spreading_loss_db(double range_m, double spreading_exponent) noexcept;

/// The four ambient-noise components in dB re 1 uPa^2 per Hz (Coates 1990, as summarised by
/// Stojanovic 2007, eqs. (6)-(7)), f in kHz, and their power sum.
struct AmbientNoise {
  double turbulence_db;  ///< 17 - 30 log10 f
  double shipping_db;    ///< 40 + 20 (s - 0.5) + 26 log10 f - 60 log10(f + 0.03)
  double wind_db;        ///< 50 + 7.5 sqrt(w) + 20 log10 f - 40 log10(f + 0.4)
  double thermal_db;     ///< -15 + 20 log10 f
  double total_db;       ///< 10 log10 of the sum of the four linear powers
};

/// Ambient-noise PSD at `frequency_khz` for shipping activity s in [0, 1] and wind speed w (m/s).
AmbientNoise ambient_noise(double frequency_khz, double shipping_activity,
                           double wind_speed) noexcept;

/// N0_dB of eq. (2): `noise_db` in constant mode; in ambient mode the total PSD plus
/// 10 log10(noise_bandwidth_hz).
double noise_level_db(const AcousticParams& params) noexcept;

/// Range used by every SNR formula: max(distance, min_range) in m. Guards log10(0) at the buoy.
double clamped_range(double distance_m, double min_range_m) noexcept;

/// Deterministic SNR of eq. (2) without shadowing and multipath, in dB, at a range (m):
/// K_dB - 10 k# log10(d) - A(d, f) - N0_dB with d clamped to params.min_range.
double path_loss_snr_db(const AcousticParams& params, double range_m) noexcept;

/// The predictor's epsilon of eq. (5) implied by these acoustics at a nominal range (m):
/// N0_dB + A(range, f). The paper's distance-free epsilon is this at short range; with the
/// defaults it is -100 dB + 0.006 dB/m * range.
double nominal_epsilon_db(const AcousticParams& params, double range_m) noexcept;

}  // namespace auvplan::channel
