#pragma once
// Builds viz::EpisodeView from an episode log (the table env::EpisodeLog
// writes and io::read_csv reads back), for the Fig. 9 panels and the video.

#include <limits>
#include <string>

#include "auvplan/core/table.hpp"
#include "auvplan/viz/views.hpp"

namespace auvplan::viz {

/// Which per-buoy SNR columns fill EpisodeView::snr_db.
enum class EpisodeSnr {
  predicted,  // snr_pred_<buoy>: the predictor's eq. (3), as the paper's Fig. 9(d) plots
  true_mean,  // snr_true_<buoy>: the true channel's mean, eq. (2) without multipath
};

/// Options of episode_view.
struct EpisodeViewOptions {
  EpisodeSnr snr = EpisodeSnr::predicted;
  double snr_threshold_db = 25.0;  // dB, SNR_th of the config (reward.snr_threshold_db); NaN = none
  std::string name;                // EpisodeView::name, shown in titles; may be empty
};

/// The drawing view of an episode log, one entry per row:
///   t, x, y, z, psi        from the columns of those names (required);
///   snr_db, buoy_names     from snr_pred_<buoy> (or snr_true_<buoy>) in column order,
///                          0 x 0 when there are none;
///   snr_max_db             from snr_max when present (the predicted SNR_max);
///   clearance, obstacle_names from clearance_<obstacle> in column order (+inf = out of
///                          range), 0 x 0 when there are none;
///   tau                    the achieved wrench tau_u, tau_v, tau_w, tau_r, 0 x 0 unless all four.
/// Throws ConfigError naming the first missing required column, or when a row
/// has another width than the header.
EpisodeView episode_view(const Table& log, const EpisodeViewOptions& options = {});

}  // namespace auvplan::viz
