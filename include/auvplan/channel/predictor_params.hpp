#pragma once
// Parameters of the SNR predictor of eqs. (3)-(5) (regression-kriging / universal kriging on
// the log-distance path-loss trend) and of its maximum-likelihood hyperparameter fit.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::channel {

/// 2 x 2 matrix (the trend's normal equations and covariance). Not in core/types.hpp because
/// only the channel module needs it.
using Mat2 = Eigen::Matrix2d;

/// How theta = [K_dB, k#] of eq. (3) is obtained from the measurements.
enum class TrendMode {
  gls,    ///< generalised least squares, Omega-weighted (universal kriging); the default
  ols,    ///< ordinary least squares, as in the paper; variance treats theta as known
  fixed,  ///< theta = PredictorParams::theta_fixed (e.g. the paper's theta* = [-50, 3.95])
};
std::string to_string(TrendMode mode);
/// Parses "gls", "ols" or "fixed"; returns false otherwise and leaves `out` untouched.
bool parse_trend_mode(const std::string& text, TrendMode& out);

/// Covariance hyperparameters of the residual SNR field: shadowing with exponential
/// correlation plus white multipath, Omega = s^2 R(L) + m^2 I (+ jitter I).
struct KrigingHyperparams {
  double sigma_sh_db = 3.3419;      // s, shadowing standard deviation, dB; (0, 50]
  double correlation_length = 2.0;  // L, shadowing correlation distance, m; (0, 1e4]
  double sigma_mp_db = 1.0;         // m, multipath standard deviation, dB; [0, 50]
};

/// Everything an SnrPredictor needs besides the buoy position and capacity.
struct PredictorParams {
  double epsilon_db = -100.0;  // epsilon of eq. (5), dB; finite (paper: -100 dBm)
  TrendMode trend = TrendMode::gls;
  Vec2 theta_fixed = Vec2(-50.0, 3.95);  // [K_dB (dB), k# (-)] for trend = fixed; finite
  KrigingHyperparams hyper;              // initial / current covariance hyperparameters
  double min_range = 0.1;                // range clamp in h(x) of eq. (4), m; (0, 100]
  bool share_theta = true;               // MultiBuoyPredictor: one theta for all buoys
  double jitter_floor_rel = 1e-10;       // first jitter, times s^2 + m^2; (0, 1e-3]
  double pivot_tol_rel = 1e-9;  // accept Cholesky if every pivot^2 >= this * (s^2 + m^2); (0, 1e-2]
  // Give up beyond this jitter, times s^2 + m^2;
  // [max(jitter_floor_rel, kJitterOverPivot * pivot_tol_rel), 1].
  double jitter_max_rel = 1e-2;
};

/// jitter_max_rel must be at least this times pivot_tol_rel (validate explains why).
inline constexpr double kJitterOverPivot = 100.0;

/// Objective maximised by the hyperparameter fit.
enum class HyperObjective {
  reml,  ///< restricted likelihood: accounts for the 2 trend parameters estimated by GLS
  ml,    ///< profile likelihood with theta at its GLS value (or theta_fixed)
};
std::string to_string(HyperObjective objective);
bool parse_hyper_objective(const std::string& text, HyperObjective& out);

/// Options of SnrPredictor::fit_hyperparameters: bounded derivative-free search (NLopt
/// LN_BOBYQA) on the logs of the standard deviations and of L, from seeded multistarts.
struct HyperFitOptions {
  HyperObjective objective = HyperObjective::reml;
  bool fit_sigma_sh = true;               // estimate s (else keep the current value)
  bool fit_correlation_length = true;     // estimate L
  bool fit_sigma_mp = true;               // estimate m
  double sigma_sh_min_db = 0.1;           // bound, dB; (0, sigma_sh_max_db)
  double sigma_sh_max_db = 30.0;          // bound, dB; <= 50
  double correlation_length_min = 0.05;   // bound, m; (0, correlation_length_max)
  double correlation_length_max = 100.0;  // bound, m; <= 1e4
  double sigma_mp_min_db = 0.01;          // bound, dB; (0, sigma_mp_max_db)
  double sigma_mp_max_db = 20.0;          // bound, dB; <= 50
  int multistarts = 4;     // starts: the current values, then seeded uniform in log-box; [1, 100]
  std::uint64_t seed = 0;  // multistart seed
  int max_evaluations = 300;  // per start; [10, 100000]
  double x_tol_rel = 1e-5;    // relative tolerance on the log-parameters; (0, 0.1]
};

/// Outcome of a hyperparameter fit. Non-convergence is reported here, never thrown.
struct HyperFitResult {
  KrigingHyperparams hyper;     ///< best hyperparameters found (now installed in the predictor)
  Vec2 theta = Vec2::Zero();    ///< theta in use after the fit
  double log_likelihood = 0.0;  ///< objective value at `hyper` (natural log)
  double initial_log_likelihood = 0.0;  ///< objective at the hyperparameters before the fit
  int evaluations = 0;                  ///< likelihood evaluations over all starts
  int starts = 0;                       ///< starts run
  bool converged = false;               ///< at least one start ended on a tolerance criterion
  std::string message;                  ///< NLopt's result for the best start
};

Issues validate(const KrigingHyperparams& params,
                const std::string& prefix = "channel.predictor.hyper");
Issues validate(const PredictorParams& params, const std::string& prefix = "channel.predictor");
Issues validate(const HyperFitOptions& options, const std::string& prefix = "channel.hyper_fit");

}  // namespace auvplan::channel
