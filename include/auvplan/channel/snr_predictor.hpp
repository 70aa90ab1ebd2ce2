#pragma once
// SNR prediction for one buoy, eqs. (3)-(5) of the paper:
//   SNR^(x) = h(x) theta - epsilon + Xi^T Omega^-1 (Y - H theta + epsilon),
//   h(x) = [1, -10 log10(max(||x - P_B||, min_range))],
// read as regression kriging: the measurements satisfy y_i + epsilon = h_i theta + s(x_i) + e_i
// with s a zero-mean Gaussian field of covariance s^2 exp(-||x - x'|| / L) (shadowing) and e_i
// white with variance m^2 (multipath). Omega = s^2 R + (m^2 + jitter) I is n x n, Xi = s^2 r(x)
// is n x 1, H is n x 2 with rows h_i. theta is estimated by GLS (default), OLS or held fixed;
// (s, L, m) by maximum (restricted) likelihood with NLopt. See docs/MODEL.md, "SNR predictor".
//
// Numerics: Omega = L L^T is kept as a lower Cholesky factor of preallocated capacity. The
// whitened regressors H~ = L^-1 H (n x 2) and data z~ = L^-1 (Y + epsilon) grow by one row
// per measurement, so the GLS normal equations H~^T H~ theta = H~^T z~ and alpha =
// Omega^-1 (Y + epsilon - H theta) = L^-T (z~ - H~ theta) are updated in O(n^2) per added
// measurement and equal a from-scratch fit at the same hyperparameters.

#include <span>

#include <Eigen/Core>

#include "auvplan/channel/predictor_params.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::channel {

class SnrPredictor;
namespace detail {
struct PredictorAccess;
}  // namespace detail

/// Predicted SNR at a point: mean (eq. (3)) and variances.
struct SnrPrediction {
  double mean_db = 0.0;              ///< eq. (3), dB
  double variance_db2 = 0.0;         ///< of a new measurement there: latent + m^2, dB^2
  double latent_variance_db2 = 0.0;  ///< of the noise-free SNR (trend + shadowing), dB^2
};

/// Scratch for SnrPredictor::predict: two vectors of the predictor's capacity.
struct SnrPredictorWorkspace {
  Eigen::VectorXd xi;  ///< Xi = s^2 r(x), n x 1 used
  Eigen::VectorXd v;   ///< L^-1 Xi
};

/// Outcome of add_measurement. A rejected measurement leaves the predictor unchanged.
enum class AddStatus { added, rejected_non_finite };

/// Numerical health of the factorisation, for logs and tests.
struct SnrPredictorDiagnostics {
  int size = 0;              ///< measurements held, n
  int capacity = 0;          ///< rows preallocated
  double jitter = 0.0;       ///< absolute jitter on the diagonal of Omega, dB^2
  double jitter_rel = 0.0;   ///< jitter / (s^2 + m^2)
  int jitter_raises = 0;     ///< times the jitter ladder stepped up (cumulative)
  int refactorizations = 0;  ///< O(n^3) factorisations (fits, jitter raises, new hyperparameters)
  int reallocations = 0;     ///< times the capacity was exceeded and storage grew (allocates)
  double min_pivot = 0.0;    ///< smallest diagonal entry of L, dB (0 when n = 0)
  bool theta_identifiable = false;  ///< measurements span >= 2 distinct ranges
};

/// Predictor of the SNR (dB) between the vehicle at x (m, inertial frame) and one buoy.
///
/// Life cycle: construct with a capacity, fit() on a survey (which sets theta for gls/ols and
/// needs >= 2 distinct ranges; fixed mode accepts an empty survey), then add_measurement()
/// along the path and predict_mean() / predict() at will. Within capacity, add_measurement,
/// predict_mean and predict do not allocate. Not thread-safe for writes; predict(x) without
/// a workspace uses an internal one and must not be called concurrently on one object (use
/// predict(x, ws) with one workspace per thread instead).
class SnrPredictor {
 public:
  /// Throws ConfigError on invalid params (paths "channel.predictor.*"), non-finite buoy or
  /// capacity < 1.
  SnrPredictor(const PredictorParams& params, const Vec3& buoy, int capacity);

  /// Replaces all measurements by (positions[i], snr_db[i]), factorises Omega at the current
  /// hyperparameters and sets theta. Throws auvplan::Error if gls/ols and the positions do not
  /// span two distinct ranges (theta would be undetermined) or on any non-finite value, and
  /// ConfigError if the spans differ in size. Grows the capacity if needed.
  void fit(std::span<const Vec3> positions, std::span<const double> snr_db);

  /// Appends one measurement: O(n^2) bordered Cholesky update, theta refreshed (GLS/OLS
  /// normal equations updated, not refactorised), alpha refreshed. If the new pivot is below
  /// the tolerance the jitter is raised and Omega refactorised (reported in diagnostics()).
  /// Requires is_fitted(). Allocates only when size() == capacity().
  AddStatus add_measurement(const Vec3& pos, double snr_db);

  /// Eq. (3) at pos, dB. O(n), noexcept, no allocation. Requires is_fitted() (debug check).
  double predict_mean(const Vec3& pos) const noexcept;

  /// Mean and variances at pos. O(n^2) (one triangular solve), no allocation. The latent
  /// variance is s^2 - Xi^T Omega^-1 Xi, plus in GLS mode the universal-kriging term
  /// u^T (H^T Omega^-1 H)^-1 u with u = h - H^T Omega^-1 Xi; clamped at >= 0.
  SnrPrediction predict(const Vec3& pos) const noexcept;
  SnrPrediction predict(const Vec3& pos, SnrPredictorWorkspace& ws) const noexcept;
  /// A workspace sized for the current capacity.
  SnrPredictorWorkspace make_workspace() const;

  /// The trend part h(x) theta - epsilon of eq. (3) (path loss only, no kriging), dB.
  double trend_db(const Vec3& pos) const noexcept;
  /// h(x) of eq. (4), 1 x 2 as a column: [1, -10 log10(max(||x - P_B||, min_range))].
  Vec2 regressor(const Vec3& pos) const noexcept;

  /// Maximum-likelihood (or REML) estimate of (s, L, m) over the current measurements. The
  /// likelihood profiles theta by GLS whatever the trend mode (fixed mode: theta_fixed, and
  /// REML = ML). Installs the best values, refactorises and refreshes theta. Throws
  /// ConfigError on invalid options; non-convergence is reported in the result.
  HyperFitResult fit_hyperparameters(const HyperFitOptions& options = {});

  /// Installs new hyperparameters (validated; ConfigError) and refactorises, O(n^3).
  void set_hyperparameters(const KrigingHyperparams& hyper);

  /// Log-likelihood (natural log) of the current measurements at the current hyperparameters
  /// with theta profiled by GLS (theta_fixed in fixed mode); REML drops 2 dof and adds
  /// -0.5 log det(H^T Omega^-1 H).
  double log_likelihood(HyperObjective objective = HyperObjective::reml) const noexcept;

  bool is_fitted() const noexcept { return fitted_; }
  int size() const noexcept { return n_; }
  int capacity() const noexcept { return cap_; }
  const Vec3& buoy() const noexcept { return buoy_; }
  const PredictorParams& params() const noexcept { return params_; }
  const KrigingHyperparams& hyperparameters() const noexcept { return hyper_; }
  /// theta = [K_dB (dB), k# (-)] in use.
  const Vec2& theta() const noexcept { return theta_; }
  /// (H^T Omega^-1 H)^-1 in GLS mode (the GLS covariance of theta, 2 x 2); zero otherwise.
  const Mat2& theta_covariance() const noexcept { return theta_cov_; }
  SnrPredictorDiagnostics diagnostics() const noexcept;
  /// Stored measurement i: position (m) and SNR (dB).
  Vec3 position(int i) const noexcept { return pos_.col(i); }
  double measurement(int i) const noexcept { return y_(i); }

 private:
  friend struct detail::PredictorAccess;

  void reserve_(int capacity);
  // Replaces the measurements and factorises Omega; does not touch theta. Throws on
  // mismatched sizes or non-finite values, naming `who`.
  void load_(std::span<const Vec3> positions, std::span<const double> snr_db, const char* who);
  double scale_() const noexcept;
  // Factorises Omega from scratch, trying jitters start, 10 start, ... Returns false if even
  // jitter_max fails (only with non-finite data); the state is then unusable.
  bool refactor_(double start_jitter);
  bool append_(const Vec3& pos, double snr_db);
  void set_theta_(const Vec2& theta, const Mat2& theta_cov) noexcept;
  double weighted_rss_(const Vec2& theta) const noexcept;
  double log_det_omega_() const noexcept;
  bool identifiable_() const noexcept;

  PredictorParams params_;
  Vec3 buoy_;
  KrigingHyperparams hyper_;
  int n_ = 0;
  int cap_ = 0;
  bool fitted_ = false;

  Eigen::Matrix<double, 3, Eigen::Dynamic> pos_;      // 3 x cap, measurement positions
  Eigen::VectorXd y_;                                 // cap, measured SNR (dB)
  Eigen::Matrix<double, Eigen::Dynamic, 2> h_;        // cap x 2, rows h_i of eq. (4)
  Eigen::MatrixXd chol_;                              // cap x cap, lower triangle = L
  Eigen::Matrix<double, Eigen::Dynamic, 2> h_white_;  // cap x 2, L^-1 H
  Eigen::VectorXd z_white_;                           // cap, L^-1 (Y + epsilon)
  Eigen::VectorXd alpha_;                             // cap, Omega^-1 (Y + epsilon - H theta)
  Eigen::VectorXd scratch_;                           // cap, new row of L during append
  mutable SnrPredictorWorkspace ws_;

  Mat2 a_gls_ = Mat2::Zero();           // H~^T H~
  Vec2 c_gls_ = Vec2::Zero();           // H~^T z~
  Mat2 a_ols_ = Mat2::Zero();           // H^T H
  Vec2 c_ols_ = Vec2::Zero();           // H^T (Y + epsilon)
  double h2_min_ = 0.0, h2_max_ = 0.0;  // range of -10 log10 d over the measurements

  Vec2 theta_ = Vec2::Zero();
  Mat2 theta_cov_ = Mat2::Zero();
  double jitter_ = 0.0;
  int jitter_raises_ = 0;
  int refactorizations_ = 0;
  int reallocations_ = 0;
};

}  // namespace auvplan::channel
