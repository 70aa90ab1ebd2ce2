#pragma once
// SNR_max of Section III-A: the best link over all buoys.

namespace auvplan::channel {

/// max_j SNR_j (dB) and the 0-based buoy j attaining it; buoy = -1 when there are no buoys.
struct SnrMax {
  double snr_db = 0.0;
  int buoy = -1;
};

}  // namespace auvplan::channel
