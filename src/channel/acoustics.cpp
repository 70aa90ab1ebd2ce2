#include "auvplan/channel/acoustics.hpp"

#include <algorithm>
#include <cmath>

namespace auvplan::channel {

double thorp_absorption_db_per_km(double frequency_khz) noexcept {
  const double f2 = frequency_khz * frequency_khz;
  return 0.11 * f2 / (1.0 + f2) + 44.0 * f2 / (4100.0 + f2) + 2.75e-4 * f2 + 0.003;
}

double absorption_loss_db(double range_m, double frequency_khz) noexcept {
  return range_m * 1e-3 * thorp_absorption_db_per_km(frequency_khz);
}

double spreading_loss_db(double range_m, double spreading_exponent) noexcept {
  return 10.0 * spreading_exponent * std::log10(range_m);
}

AmbientNoise ambient_noise(double frequency_khz, double shipping_activity,
                           double wind_speed) noexcept {
  const double lf = std::log10(frequency_khz);
  AmbientNoise n{};
  n.turbulence_db = 17.0 - 30.0 * lf;
  n.shipping_db =
      40.0 + 20.0 * (shipping_activity - 0.5) + 26.0 * lf - 60.0 * std::log10(frequency_khz + 0.03);
  n.wind_db =
      50.0 + 7.5 * std::sqrt(wind_speed) + 20.0 * lf - 40.0 * std::log10(frequency_khz + 0.4);
  n.thermal_db = -15.0 + 20.0 * lf;
  // Independent sources add in linear power, not in dB.
  const double total = std::pow(10.0, 0.1 * n.turbulence_db) + std::pow(10.0, 0.1 * n.shipping_db) +
                       std::pow(10.0, 0.1 * n.wind_db) + std::pow(10.0, 0.1 * n.thermal_db);
  n.total_db = 10.0 * std::log10(total);
  return n;
}

double noise_level_db(const AcousticParams& params) noexcept {
  if (params.noise_mode == NoiseMode::constant) return params.noise_db;
  return ambient_noise(params.frequency_khz, params.shipping_activity, params.wind_speed).total_db +
         10.0 * std::log10(params.noise_bandwidth_hz);
}

double clamped_range(double distance_m, double min_range_m) noexcept {
  return std::max(distance_m, min_range_m);
}

double path_loss_snr_db(const AcousticParams& params, double range_m) noexcept {
  const double d = clamped_range(range_m, params.min_range);
  return params.source_level_db - spreading_loss_db(d, params.spreading_exponent) -
         absorption_loss_db(d, params.frequency_khz) - noise_level_db(params);
}

double nominal_epsilon_db(const AcousticParams& params, double range_m) noexcept {
  return noise_level_db(params) + absorption_loss_db(range_m, params.frequency_khz);
}

}  // namespace auvplan::channel
