#pragma once
// The simulated ("true") underwater acoustic channel of eq. (2): what the vehicle's modem would
// measure from each surface buoy. The planner never sees this model directly; it learns it
// through SnrPredictor from measurements drawn with true_snr_db().

#include <cstdint>
#include <vector>

#include "auvplan/channel/channel_params.hpp"
#include "auvplan/channel/shadowing_field.hpp"
#include "auvplan/channel/snr_max.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::channel {

/// Immutable channel model over a fixed set of buoys (positions in m, inertial frame, z up,
/// surface at z = 0). Shadowing fields are drawn at construction, one independent field per
/// buoy from Rng::derived(seed, j), so a channel is a deterministic function of (params,
/// buoys, seed). All queries are noexcept and allocation-free; buoy indices are 0-based and
/// must be in [0, num_buoys()) (checked in debug builds).
class Channel {
 public:
  /// Throws ConfigError naming every invalid field (paths "channel.*") or non-finite buoy.
  Channel(const ChannelParams& params, std::vector<Vec3> buoys, std::uint64_t seed);

  /// Eq. (2) including multipath: mean_snr_db + sigma_MP * N(0, 1) drawn from `multipath`
  /// (one normal deviate per call); `multipath == nullptr` gives mu_MP = 0. dB.
  double true_snr_db(const Vec3& pos, int buoy, Rng* multipath) const noexcept;

  /// Eq. (2) without multipath fading (its mean over mu_MP): path loss plus shadowing, dB.
  double mean_snr_db(const Vec3& pos, int buoy) const noexcept;

  /// Eq. (2) without shadowing and multipath: K_dB - 10 k# log10(d) - A(d, f) - N0_dB, dB.
  double path_loss_snr_db(const Vec3& pos, int buoy) const noexcept;

  /// Shadowing term sigma_SH(pos, j) in dB.
  double shadowing_db(const Vec3& pos, int buoy) const noexcept;

  /// Clamped range max(||pos - P_Bj||, min_range) in m used in all of the above.
  double range(const Vec3& pos, int buoy) const noexcept;

  /// max_j mean_snr_db(pos, j) and its argmax.
  SnrMax max_mean_snr(const Vec3& pos) const noexcept;

  /// N0_dB in use (constant or ambient-model value), dB.
  double noise_db() const noexcept { return noise_db_; }
  int num_buoys() const noexcept { return static_cast<int>(buoys_.size()); }
  const std::vector<Vec3>& buoys() const noexcept { return buoys_; }
  const ChannelParams& params() const noexcept { return params_; }
  const ShadowingField& shadowing_field(int buoy) const noexcept;

 private:
  ChannelParams params_;
  std::vector<Vec3> buoys_;
  std::vector<ShadowingField> fields_;
  double noise_db_ = 0.0;
  double absorption_db_per_m_ = 0.0;
};

}  // namespace auvplan::channel
