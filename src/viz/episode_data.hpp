#pragma once
// Internal: what the episode page and the video derive from an EpisodeView.

#include <string>
#include <vector>

#include "auvplan/viz/views.hpp"

namespace auvplan::viz::detail {

struct EpisodeData {
  std::vector<std::string> buoy_names;      // one per snr_db column
  std::vector<std::string> obstacle_names;  // one per clearance column
  std::vector<double> snr_max;              // n entries, or empty when neither given nor logged
  long last = -1;                           // last step with a finite x-y position, -1 if none

  std::size_t last_u() const noexcept { return static_cast<std::size_t>(last); }
};

/// Names default to the scene's labels when the column counts match, else to
/// "B<j>" / "O<k>"; SNR_max defaults to the row maximum of the finite SNRs.
/// Precondition: validate(ep) is empty.
EpisodeData episode_data(const SceneView& scene, const EpisodeView& ep);

}  // namespace auvplan::viz::detail
