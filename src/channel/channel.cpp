#include "auvplan/channel/channel.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "auvplan/channel/acoustics.hpp"
#include "auvplan/core/validate.hpp"

namespace auvplan::channel {

Channel::Channel(const ChannelParams& params, std::vector<Vec3> buoys, std::uint64_t seed)
    : params_(params), buoys_(std::move(buoys)) {
  Issues issues = validate(params_, "channel");
  const IssueSink sink(issues, "channel.buoys");
  for (std::size_t j = 0; j < buoys_.size(); ++j) {
    // Built with += : GCC 12 raises a false -Wrestrict on "literal" + std::string at -O3.
    std::string key = "[";
    key += std::to_string(j);
    key += ']';
    sink.finite_all(key, buoys_[j]);
  }
  if (!issues.empty()) throw ConfigError("Channel: " + format_issues(issues));

  noise_db_ = noise_level_db(params_.acoustic);
  absorption_db_per_m_ = 1e-3 * thorp_absorption_db_per_km(params_.acoustic.frequency_khz);
  // One independent stream per buoy, so adding a buoy does not change the others' fields.
  fields_.reserve(buoys_.size());
  for (std::size_t j = 0; j < buoys_.size(); ++j)
    fields_.emplace_back(params_.shadowing, Rng::derived(seed, j).next_u64());
}

double Channel::range(const Vec3& pos, int buoy) const noexcept {
  AUVPLAN_DCHECK(buoy >= 0 && buoy < num_buoys(),
                 "buoy index " << buoy << " not in [0, " << num_buoys() << ")");
  return clamped_range((pos - buoys_[static_cast<std::size_t>(buoy)]).norm(),
                       params_.acoustic.min_range);
}

double Channel::path_loss_snr_db(const Vec3& pos, int buoy) const noexcept {
  const double d = range(pos, buoy);
  const AcousticParams& a = params_.acoustic;
  return a.source_level_db - spreading_loss_db(d, a.spreading_exponent) - absorption_db_per_m_ * d -
         noise_db_;
}

double Channel::shadowing_db(const Vec3& pos, int buoy) const noexcept {
  AUVPLAN_DCHECK(buoy >= 0 && buoy < num_buoys(),
                 "buoy index " << buoy << " not in [0, " << num_buoys() << ")");
  return fields_[static_cast<std::size_t>(buoy)].value(pos);
}

double Channel::mean_snr_db(const Vec3& pos, int buoy) const noexcept {
  return path_loss_snr_db(pos, buoy) + shadowing_db(pos, buoy);
}

double Channel::true_snr_db(const Vec3& pos, int buoy, Rng* multipath) const noexcept {
  const double mp = multipath != nullptr ? params_.multipath_sigma_db * multipath->normal() : 0.0;
  return mean_snr_db(pos, buoy) + mp;
}

SnrMax Channel::max_mean_snr(const Vec3& pos) const noexcept {
  SnrMax best;
  for (int j = 0; j < num_buoys(); ++j) {
    const double s = mean_snr_db(pos, j);
    if (best.buoy < 0 || s > best.snr_db) best = {s, j};
  }
  return best;
}

const ShadowingField& Channel::shadowing_field(int buoy) const noexcept {
  AUVPLAN_DCHECK(buoy >= 0 && buoy < num_buoys(),
                 "buoy index " << buoy << " not in [0, " << num_buoys() << ")");
  return fields_[static_cast<std::size_t>(buoy)];
}

}  // namespace auvplan::channel
