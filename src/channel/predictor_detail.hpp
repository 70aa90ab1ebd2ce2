#pragma once
// Internals shared by SnrPredictor and MultiBuoyPredictor: access to a predictor's factor
// state, the theta solve over a group of buoys and the hyperparameter likelihood.

#include <span>

#include "auvplan/channel/snr_predictor.hpp"

namespace auvplan::channel::detail {

/// Regressor spread (in dB of -10 log10 d) below which theta counts as unidentifiable:
/// ranges that differ by less than a factor 1 + 2.3e-7.
inline constexpr double kMinRegressorSpread = 1e-6;

struct PredictorAccess {
  static bool refactor(SnrPredictor& p, const KrigingHyperparams& hyper);
  static bool append(SnrPredictor& p, const Vec3& pos, double snr_db) {
    return p.append_(pos, snr_db);
  }
  static void load(SnrPredictor& p, std::span<const Vec3> pos, std::span<const double> snr,
                   const char* who) {
    p.load_(pos, snr, who);
  }
  static void set_theta(SnrPredictor& p, const Vec2& theta, const Mat2& cov) noexcept {
    p.set_theta_(theta, cov);
  }
  static void set_fitted(SnrPredictor& p, bool fitted) noexcept { p.fitted_ = fitted; }
  static double weighted_rss(const SnrPredictor& p, const Vec2& theta) noexcept {
    return p.weighted_rss_(theta);
  }
  static double log_det(const SnrPredictor& p) noexcept { return p.log_det_omega_(); }
  static const Mat2& a_gls(const SnrPredictor& p) noexcept { return p.a_gls_; }
  static const Vec2& c_gls(const SnrPredictor& p) noexcept { return p.c_gls_; }
  static const Mat2& a_ols(const SnrPredictor& p) noexcept { return p.a_ols_; }
  static const Vec2& c_ols(const SnrPredictor& p) noexcept { return p.c_ols_; }
  static double h2_min(const SnrPredictor& p) noexcept { return p.h2_min_; }
  static double h2_max(const SnrPredictor& p) noexcept { return p.h2_max_; }
};

/// True when the group's measurements (pooled if `shared`, else each predictor's own) span
/// two distinct ranges, so the 2 x 2 normal equations are non-singular.
bool identifiable(std::span<const SnrPredictor> group, bool shared) noexcept;

/// Solves theta for the group per its trend mode (pooled normal equations if `shared`, one
/// solve per predictor otherwise) and installs it, refreshing every alpha. Throws
/// auvplan::Error naming `who` when theta is not identifiable.
void assign_theta(std::span<SnrPredictor> group, bool shared, const char* who);

/// Log-likelihood (natural log) of the group at its current factorisation, theta profiled by
/// GLS (pooled if `shared`) or fixed; -inf when theta is not identifiable.
double group_log_likelihood(std::span<const SnrPredictor> group, bool shared,
                            HyperObjective objective) noexcept;

/// Maximises group_log_likelihood over the active hyperparameters (shared by the whole
/// group) with NLopt LN_BOBYQA from seeded multistarts; installs the best and assigns theta.
HyperFitResult fit_hyperparameters(std::span<SnrPredictor> group, bool shared,
                                   const HyperFitOptions& options);

}  // namespace auvplan::channel::detail
