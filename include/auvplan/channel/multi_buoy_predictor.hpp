#pragma once
// One SnrPredictor per surface buoy and the SNR_max of Section III-A over them.
//
// Theta sharing (PredictorParams::share_theta, default true): all buoys use the same modem,
// carrier and water, and the paper gives a single theta* = [-50, 3.95], so theta is by default
// estimated once from the pooled measurements of all buoys. The shadowing fields of different
// buoys are independent, so the joint Omega is block-diagonal and the pooled GLS normal
// equations are the sums of the per-buoy ones; the hyperparameters (s, L, m) are likewise
// shared and fitted on the summed log-likelihood. With share_theta = false every buoy keeps
// its own theta (and still shares the hyperparameters).

#include <span>
#include <vector>

#include "auvplan/channel/snr_max.hpp"
#include "auvplan/channel/snr_predictor.hpp"

namespace auvplan::channel {

/// One SNR sample from buoy `buoy` (0-based) with the vehicle at `pos` (m, inertial frame).
struct SnrMeasurement {
  int buoy = 0;
  Vec3 pos = Vec3::Zero();
  double snr_db = 0.0;  // dB
};

/// Predictors for m_B buoys with shared or per-buoy theta. Same life cycle and allocation
/// guarantees as SnrPredictor; predict_max and predict_all are O(sum n_j) and allocation-free.
class MultiBuoyPredictor {
 public:
  /// Throws ConfigError on invalid params, non-finite buoys, no buoys or capacity < 1.
  MultiBuoyPredictor(const PredictorParams& params, const std::vector<Vec3>& buoys,
                     int capacity_per_buoy);

  /// Replaces all measurements and sets theta. Throws ConfigError for a buoy index out of
  /// range and auvplan::Error when theta is not identifiable (fewer than two distinct ranges,
  /// pooled over buoys if theta is shared, per buoy otherwise) or on non-finite values.
  void fit(std::span<const SnrMeasurement> survey);

  /// Appends one measurement to buoy `buoy` (O(n_j^2)), then refreshes theta and, when
  /// shared, every buoy's alpha (O(sum n_j^2)). Requires is_fitted(); a buoy index out of
  /// range is a programmer error (AUVPLAN_CHECK).
  AddStatus add_measurement(int buoy, const Vec3& pos, double snr_db);
  AddStatus add_measurement(const SnrMeasurement& m) {
    return add_measurement(m.buoy, m.pos, m.snr_db);
  }

  /// SNR_max(pos) = max_j predicted mean SNR_j (eq. (3)) and its argmax, dB.
  SnrMax predict_max(const Vec3& pos) const noexcept;

  /// Writes predict_mean for every buoy into out_db[0 .. num_buoys()); out_db.size() must be
  /// >= num_buoys() (checked in debug builds).
  void predict_all(const Vec3& pos, std::span<double> out_db) const noexcept;

  /// Shared hyperparameters by (restricted) maximum likelihood over all buoys' measurements.
  HyperFitResult fit_hyperparameters(const HyperFitOptions& options = {});
  /// Installs new hyperparameters on every buoy (ConfigError if invalid), O(sum n_j^3).
  void set_hyperparameters(const KrigingHyperparams& hyper);

  /// Summed log-likelihood of all buoys at the current hyperparameters (theta profiled).
  double log_likelihood(HyperObjective objective = HyperObjective::reml) const noexcept;

  bool is_fitted() const noexcept { return fitted_; }
  int num_buoys() const noexcept { return static_cast<int>(preds_.size()); }
  const SnrPredictor& predictor(int buoy) const;
  /// Theta of buoy 0 (all buoys' when shared).
  const Vec2& theta() const noexcept { return preds_.front().theta(); }
  const KrigingHyperparams& hyperparameters() const noexcept {
    return preds_.front().hyperparameters();
  }
  const PredictorParams& params() const noexcept { return params_; }

 private:
  PredictorParams params_;
  std::vector<SnrPredictor> preds_;
  bool fitted_ = false;
};

}  // namespace auvplan::channel
