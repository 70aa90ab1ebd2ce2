#include "viz/episode_data.hpp"

#include <cmath>
#include <limits>

namespace auvplan::viz::detail {

namespace {

std::vector<std::string> names_for(const std::vector<std::string>& given, Eigen::Index columns,
                                   const std::vector<std::string>& scene_labels,
                                   const std::string& prefix) {
  if (!given.empty()) return given;
  if (static_cast<Eigen::Index>(scene_labels.size()) == columns) return scene_labels;
  std::vector<std::string> out;
  for (Eigen::Index j = 0; j < columns; ++j) {
    std::string name = prefix;  // appended, not operator+: GCC 12 PR 105329
    name.append(std::to_string(j + 1));
    out.push_back(std::move(name));
  }
  return out;
}

}  // namespace

EpisodeData episode_data(const SceneView& scene, const EpisodeView& ep) {
  EpisodeData d;
  d.buoy_names = names_for(ep.buoy_names, ep.snr_db.cols(), buoy_labels(scene), "B");
  d.obstacle_names = names_for(ep.obstacle_names, ep.clearance.cols(), obstacle_labels(scene), "O");
  const std::size_t n = ep.t.size();
  if (static_cast<std::size_t>(ep.snr_max_db.size()) == n) {
    d.snr_max.assign(ep.snr_max_db.data(), ep.snr_max_db.data() + n);
  } else if (ep.snr_db.size() > 0) {
    // SNR_max of eq. (3) over the buoys whose SNR is known at that step.
    d.snr_max.assign(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < n; ++k)
      for (Eigen::Index j = 0; j < ep.snr_db.cols(); ++j) {
        const double v = ep.snr_db(static_cast<Eigen::Index>(k), j);
        if (std::isfinite(v) && !(v <= d.snr_max[k])) d.snr_max[k] = v;
      }
  }
  for (std::size_t k = n; k-- > 0;)
    if (std::isfinite(ep.x[k]) && std::isfinite(ep.y[k])) {
      d.last = static_cast<long>(k);
      break;
    }
  return d;
}

}  // namespace auvplan::viz::detail
