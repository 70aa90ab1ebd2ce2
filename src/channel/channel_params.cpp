#include "auvplan/channel/channel_params.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::channel {

namespace {
// IssueSink::in_range without the unit; the unit in the message saves a trip to the header.
void in_range_unit(const IssueSink& sink, const std::string& key, double v, double lo, double hi,
                   const std::string& unit) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    sink.add(key, "must be in [" + IssueSink::num(lo) + ", " + IssueSink::num(hi) + "]" +
                      (unit.empty() ? "" : " " + unit) + ", got " + IssueSink::num(v));
}
void positive_at_most(const IssueSink& sink, const std::string& key, double v, double hi,
                      const std::string& unit) {
  if (!(std::isfinite(v) && v > 0 && v <= hi))
    sink.add(key,
             "must be in (0, " + IssueSink::num(hi) + "] " + unit + ", got " + IssueSink::num(v));
}
}  // namespace

std::string to_string(NoiseMode mode) {
  return mode == NoiseMode::constant ? "constant" : "ambient";
}

bool parse_noise_mode(const std::string& text, NoiseMode& out) {
  if (text == "constant")
    out = NoiseMode::constant;
  else if (text == "ambient")
    out = NoiseMode::ambient;
  else
    return false;
  return true;
}

Issues validate(const AcousticParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  s.finite("source_level_db", p.source_level_db);
  in_range_unit(s, "spreading_exponent", p.spreading_exponent, 0.0, 10.0, "");
  in_range_unit(s, "frequency_khz", p.frequency_khz, kMinFrequencyKhz, kMaxFrequencyKhz, "kHz");
  if (p.noise_mode != NoiseMode::constant && p.noise_mode != NoiseMode::ambient)
    s.add("noise_mode", "must be 'constant' or 'ambient', got enum value " +
                            std::to_string(static_cast<int>(p.noise_mode)));
  s.finite("noise_db", p.noise_db);
  in_range_unit(s, "shipping_activity", p.shipping_activity, 0.0, 1.0, "");
  in_range_unit(s, "wind_speed", p.wind_speed, 0.0, 100.0, "m/s");
  positive_at_most(s, "noise_bandwidth_hz", p.noise_bandwidth_hz, 1e7, "Hz");
  positive_at_most(s, "min_range", p.min_range, 100.0, "m");
  return issues;
}

Issues validate(const ShadowingParams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  in_range_unit(s, "sigma_db", p.sigma_db, 0.0, 50.0, "dB");
  positive_at_most(s, "correlation_length", p.correlation_length, 1e4, "m");
  if (p.num_features < 16 || p.num_features > 8192)
    s.add("num_features", "must be in [16, 8192], got " + std::to_string(p.num_features));
  return issues;
}

Issues validate(const ChannelParams& p, const std::string& prefix) {
  Issues issues = validate(p.acoustic, prefix.empty() ? "acoustic" : prefix + ".acoustic");
  const Issues sh = validate(p.shadowing, prefix.empty() ? "shadowing" : prefix + ".shadowing");
  append(issues, sh);
  const IssueSink s(issues, prefix);
  in_range_unit(s, "multipath_sigma_db", p.multipath_sigma_db, 0.0, 50.0, "dB");
  return issues;
}

}  // namespace auvplan::channel
