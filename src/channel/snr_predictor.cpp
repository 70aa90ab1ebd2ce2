#include "auvplan/channel/snr_predictor.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "auvplan/channel/acoustics.hpp"
#include "auvplan/core/validate.hpp"
#include "channel/predictor_detail.hpp"

namespace auvplan::channel {

namespace {
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi)

double regressor_h2(const Vec3& pos, const Vec3& buoy, double min_range) noexcept {
  return -10.0 * std::log10(clamped_range((pos - buoy).norm(), min_range));
}
}  // namespace

SnrPredictor::SnrPredictor(const PredictorParams& params, const Vec3& buoy, int capacity)
    : params_(params), buoy_(buoy), hyper_(params.hyper) {
  Issues issues = validate(params_, "channel.predictor");
  const IssueSink sink(issues, "channel.predictor");
  sink.finite_all("buoy", buoy_);
  if (capacity < 1) sink.add("capacity", "must be >= 1, got " + std::to_string(capacity));
  if (!issues.empty()) throw ConfigError("SnrPredictor: " + format_issues(issues));
  reserve_(capacity);
}

void SnrPredictor::reserve_(int capacity) {
  if (capacity <= cap_) return;
  if (cap_ > 0) ++reallocations_;
  // conservativeResize keeps the top-left n x n block of L and the first n rows elsewhere.
  pos_.conservativeResize(3, capacity);
  y_.conservativeResize(capacity);
  h_.conservativeResize(capacity, 2);
  chol_.conservativeResize(capacity, capacity);
  h_white_.conservativeResize(capacity, 2);
  z_white_.conservativeResize(capacity);
  alpha_.conservativeResize(capacity);
  scratch_.resize(capacity);
  ws_.xi.resize(capacity);
  ws_.v.resize(capacity);
  cap_ = capacity;
}

double SnrPredictor::scale_() const noexcept {
  return hyper_.sigma_sh_db * hyper_.sigma_sh_db + hyper_.sigma_mp_db * hyper_.sigma_mp_db;
}

SnrPredictorWorkspace SnrPredictor::make_workspace() const {
  SnrPredictorWorkspace ws;
  ws.xi.resize(cap_);
  ws.v.resize(cap_);
  return ws;
}

Vec2 SnrPredictor::regressor(const Vec3& pos) const noexcept {
  return Vec2(1.0, regressor_h2(pos, buoy_, params_.min_range));
}

double SnrPredictor::trend_db(const Vec3& pos) const noexcept {
  return theta_(0) + theta_(1) * regressor_h2(pos, buoy_, params_.min_range) - params_.epsilon_db;
}

bool SnrPredictor::identifiable_() const noexcept {
  return n_ > 0 && h2_max_ - h2_min_ > detail::kMinRegressorSpread;
}

void SnrPredictor::load_(std::span<const Vec3> positions, std::span<const double> snr_db,
                         const char* who) {
  if (positions.size() != snr_db.size())
    throw ConfigError(std::string(who) + ": " + std::to_string(positions.size()) +
                      " positions but " + std::to_string(snr_db.size()) +
                      " SNR values; they must pair up");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!positions[i].allFinite() || !std::isfinite(snr_db[i])) {
      std::ostringstream os;
      os << who << ": measurement " << i << " is not finite (position " << positions[i].transpose()
         << ", snr " << snr_db[i] << " dB)";
      throw Error(os.str());
    }
  }
  reserve_(static_cast<int>(positions.size()));
  n_ = static_cast<int>(positions.size());
  for (int i = 0; i < n_; ++i) {
    pos_.col(i) = positions[static_cast<std::size_t>(i)];
    y_(i) = snr_db[static_cast<std::size_t>(i)];
    h_(i, 0) = 1.0;
    h_(i, 1) = regressor_h2(pos_.col(i), buoy_, params_.min_range);
  }
  fitted_ = false;
  jitter_ = 0.0;
  const bool ok = refactor_(0.0);
  // validate() makes this unreachable short of rounding beyond the ladder's 10x margin.
  if (!ok) {
    std::ostringstream os;
    os << who << ": Omega is not positive definite even with jitter "
       << params_.jitter_max_rel * scale_()
       << " dB^2 (finite data was checked); raise channel.predictor.jitter_max_rel";
    throw Error(os.str());
  }
}

bool SnrPredictor::refactor_(double start_jitter) {
  const double s2 = hyper_.sigma_sh_db * hyper_.sigma_sh_db;
  const double nugget = hyper_.sigma_mp_db * hyper_.sigma_mp_db;
  const double scale = scale_();
  const double inv_len = 1.0 / hyper_.correlation_length;
  const double max_jitter = params_.jitter_max_rel * scale;
  const Eigen::Index n = n_;
  double jitter = std::max(start_jitter, params_.jitter_floor_rel * scale);

  // Trend statistics that do not depend on the factor.
  a_ols_.setZero();
  c_ols_.setZero();
  h2_min_ = std::numeric_limits<double>::infinity();
  h2_max_ = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec2 h = h_.row(i).transpose();
    a_ols_.noalias() += h * h.transpose();
    c_ols_.noalias() += h * (y_(i) + params_.epsilon_db);
    h2_min_ = std::min(h2_min_, h(1));
    h2_max_ = std::max(h2_max_, h(1));
  }
  ++refactorizations_;
  if (n == 0) {
    jitter_ = jitter;
    a_gls_.setZero();
    c_gls_.setZero();
    return true;
  }

  // Jitter ladder: floor, x10, ... until every pivot clears the tolerance. A pivot of Omega + jI
  // is >= m^2 + j in exact arithmetic, so this only bites for duplicates with m ~ 0.
  for (;;) {
    for (Eigen::Index c = 0; c < n; ++c) {
      chol_(c, c) = s2 + nugget + jitter;
      for (Eigen::Index r = c + 1; r < n; ++r)
        chol_(r, c) = s2 * std::exp(-(pos_.col(r) - pos_.col(c)).norm() * inv_len);
    }
    Eigen::Ref<Eigen::MatrixXd> block = chol_.topLeftCorner(n, n);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(block);
    if (llt.info() == Eigen::Success) {
      const double min_pivot = block.diagonal().minCoeff();
      if (min_pivot * min_pivot >= params_.pivot_tol_rel * scale) break;
    }
    jitter *= 10.0;
    ++jitter_raises_;
    if (!(jitter <= max_jitter)) return false;
  }
  jitter_ = jitter;

  // Whitened regressors and data, and the GLS normal equations built from them.
  h_white_.topRows(n) = h_.topRows(n);
  chol_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solveInPlace(h_white_.topRows(n));
  z_white_.head(n) = y_.head(n).array() + params_.epsilon_db;
  chol_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solveInPlace(z_white_.head(n));
  a_gls_.noalias() = h_white_.topRows(n).transpose() * h_white_.topRows(n);
  c_gls_.noalias() = h_white_.topRows(n).transpose() * z_white_.head(n);
  return true;
}

bool SnrPredictor::append_(const Vec3& pos, double snr_db) {
  if (n_ == cap_) reserve_(std::max(2 * cap_, 8));
  const Eigen::Index i = n_;
  const double z = snr_db + params_.epsilon_db;
  const double h2 = regressor_h2(pos, buoy_, params_.min_range);
  pos_.col(i) = pos;
  y_(i) = snr_db;
  h_(i, 0) = 1.0;
  h_(i, 1) = h2;
  a_ols_(0, 0) += 1.0;
  a_ols_(0, 1) += h2;
  a_ols_(1, 0) += h2;
  a_ols_(1, 1) += h2 * h2;
  c_ols_(0) += z;
  c_ols_(1) += h2 * z;
  h2_min_ = i == 0 ? h2 : std::min(h2_min_, h2);
  h2_max_ = i == 0 ? h2 : std::max(h2_max_, h2);

  // Bordered Cholesky: [L 0; l^T lambda] with L l = omega_new, lambda^2 = Omega_nn - l.l.
  const double s2 = hyper_.sigma_sh_db * hyper_.sigma_sh_db;
  const double scale = scale_();
  const double inv_len = 1.0 / hyper_.correlation_length;
  Eigen::VectorBlock<Eigen::VectorXd> l = scratch_.head(i);
  for (Eigen::Index k = 0; k < i; ++k) l(k) = s2 * std::exp(-(pos - pos_.col(k)).norm() * inv_len);
  if (i > 0) chol_.topLeftCorner(i, i).triangularView<Eigen::Lower>().solveInPlace(l);
  const double lambda2 = s2 + hyper_.sigma_mp_db * hyper_.sigma_mp_db + jitter_ - l.squaredNorm();
  if (!(lambda2 >= params_.pivot_tol_rel * scale)) {
    // Too close to a singular Omega (a duplicate position with m ~ 0): raise the jitter and
    // refactorise everything, which is what a from-scratch fit of these data would do.
    n_ = static_cast<int>(i) + 1;
    ++jitter_raises_;
    return refactor_(10.0 * jitter_);
  }
  const double lambda = std::sqrt(lambda2);
  chol_.row(i).head(i) = l.transpose();
  chol_(i, i) = lambda;

  // The whitened system gains one row; earlier rows of L^-1 H and L^-1 z are unchanged.
  const double hw0 = (1.0 - l.dot(h_white_.col(0).head(i))) / lambda;
  const double hw1 = (h2 - l.dot(h_white_.col(1).head(i))) / lambda;
  const double zw = (z - l.dot(z_white_.head(i))) / lambda;
  h_white_(i, 0) = hw0;
  h_white_(i, 1) = hw1;
  z_white_(i) = zw;
  a_gls_(0, 0) += hw0 * hw0;
  a_gls_(0, 1) += hw0 * hw1;
  a_gls_(1, 0) += hw0 * hw1;
  a_gls_(1, 1) += hw1 * hw1;
  c_gls_(0) += hw0 * zw;
  c_gls_(1) += hw1 * zw;
  n_ = static_cast<int>(i) + 1;
  return true;
}

void SnrPredictor::set_theta_(const Vec2& theta, const Mat2& theta_cov) noexcept {
  theta_ = theta;
  theta_cov_ = theta_cov;
  const Eigen::Index n = n_;
  if (n == 0) return;
  // alpha = Omega^-1 (z - H theta) = L^-T (z~ - H~ theta).
  Eigen::VectorBlock<Eigen::VectorXd> alpha = alpha_.head(n);
  for (Eigen::Index i = 0; i < n; ++i)
    alpha(i) = z_white_(i) - h_white_(i, 0) * theta(0) - h_white_(i, 1) * theta(1);
  chol_.topLeftCorner(n, n).triangularView<Eigen::Lower>().transpose().solveInPlace(alpha);
}

double SnrPredictor::weighted_rss_(const Vec2& theta) const noexcept {
  double rss = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i) {
    const double r = z_white_(i) - h_white_(i, 0) * theta(0) - h_white_(i, 1) * theta(1);
    rss += r * r;
  }
  return rss;
}

double SnrPredictor::log_det_omega_() const noexcept {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i) sum += std::log(chol_(i, i));
  return 2.0 * sum;
}

void SnrPredictor::fit(std::span<const Vec3> positions, std::span<const double> snr_db) {
  load_(positions, snr_db, "SnrPredictor::fit");
  detail::assign_theta(std::span<SnrPredictor>(this, 1), false, "SnrPredictor::fit");
  fitted_ = true;
}

AddStatus SnrPredictor::add_measurement(const Vec3& pos, double snr_db) {
  AUVPLAN_CHECK(fitted_,
                "SnrPredictor::add_measurement before fit(); fit a survey first "
                "(an empty one is allowed with trend = fixed)");
  if (!pos.allFinite() || !std::isfinite(snr_db)) return AddStatus::rejected_non_finite;
  const bool ok = append_(pos, snr_db);
  AUVPLAN_CHECK(ok, "SnrPredictor::add_measurement: Omega not positive definite even with jitter "
                        << params_.jitter_max_rel * scale_() << " dB^2");
  detail::assign_theta(std::span<SnrPredictor>(this, 1), false, "SnrPredictor::add_measurement");
  return AddStatus::added;
}

double SnrPredictor::predict_mean(const Vec3& pos) const noexcept {
  AUVPLAN_DCHECK(fitted_, "SnrPredictor::predict_mean before fit()");
  const double trend = trend_db(pos);
  const double inv_len = 1.0 / hyper_.correlation_length;
  double corr = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i)
    corr += alpha_(i) * std::exp(-(pos - pos_.col(i)).norm() * inv_len);
  return trend + hyper_.sigma_sh_db * hyper_.sigma_sh_db * corr;
}

SnrPrediction SnrPredictor::predict(const Vec3& pos) const noexcept { return predict(pos, ws_); }

SnrPrediction SnrPredictor::predict(const Vec3& pos, SnrPredictorWorkspace& ws) const noexcept {
  AUVPLAN_DCHECK(fitted_, "SnrPredictor::predict before fit()");
  AUVPLAN_DCHECK(ws.xi.size() >= n_ && ws.v.size() >= n_,
                 "workspace of size " << ws.xi.size() << " for n = " << n_);
  const Eigen::Index n = n_;
  const double s2 = hyper_.sigma_sh_db * hyper_.sigma_sh_db;
  const double inv_len = 1.0 / hyper_.correlation_length;
  const Vec2 h = regressor(pos);
  SnrPrediction out;

  // Mean: trend plus Xi^T alpha.
  Eigen::VectorBlock<Eigen::VectorXd> xi = ws.xi.head(n);
  double corr = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    xi(i) = s2 * std::exp(-(pos - pos_.col(i)).norm() * inv_len);
    corr += alpha_(i) * xi(i);
  }
  out.mean_db = theta_.dot(h) - params_.epsilon_db + corr;

  // Variance: s^2 - |L^-1 Xi|^2, plus the GLS trend-uncertainty term.
  Eigen::VectorBlock<Eigen::VectorXd> v = ws.v.head(n);
  v = xi;
  if (n > 0) chol_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solveInPlace(v);
  double latent = s2 - v.squaredNorm();
  if (params_.trend == TrendMode::gls && n > 0) {
    const Vec2 u(h(0) - h_white_.col(0).head(n).dot(v), h(1) - h_white_.col(1).head(n).dot(v));
    latent += u.dot(theta_cov_ * u);
  }
  out.latent_variance_db2 = std::max(latent, 0.0);
  out.variance_db2 = out.latent_variance_db2 + hyper_.sigma_mp_db * hyper_.sigma_mp_db;
  return out;
}

void SnrPredictor::set_hyperparameters(const KrigingHyperparams& hyper) {
  const Issues issues = validate(hyper, "channel.predictor.hyper");
  if (!issues.empty())
    throw ConfigError("SnrPredictor::set_hyperparameters: " + format_issues(issues));
  const bool ok = detail::PredictorAccess::refactor(*this, hyper);
  AUVPLAN_CHECK(
      ok,
      "SnrPredictor::set_hyperparameters: Omega not positive definite even with maximum jitter");
  if (fitted_)
    detail::assign_theta(std::span<SnrPredictor>(this, 1), false,
                         "SnrPredictor::set_hyperparameters");
}

HyperFitResult SnrPredictor::fit_hyperparameters(const HyperFitOptions& options) {
  AUVPLAN_CHECK(fitted_, "SnrPredictor::fit_hyperparameters before fit()");
  return detail::fit_hyperparameters(std::span<SnrPredictor>(this, 1), false, options);
}

double SnrPredictor::log_likelihood(HyperObjective objective) const noexcept {
  return detail::group_log_likelihood(std::span<const SnrPredictor>(this, 1), false, objective);
}

SnrPredictorDiagnostics SnrPredictor::diagnostics() const noexcept {
  SnrPredictorDiagnostics d;
  d.size = n_;
  d.capacity = cap_;
  d.jitter = jitter_;
  d.jitter_rel = jitter_ / scale_();
  d.jitter_raises = jitter_raises_;
  d.refactorizations = refactorizations_;
  d.reallocations = reallocations_;
  d.min_pivot = n_ > 0 ? chol_.diagonal().head(n_).minCoeff() : 0.0;
  d.theta_identifiable = identifiable_();
  return d;
}

// ---- detail -----------------------------------------------------------------

namespace detail {

namespace {
struct Normal {
  Mat2 a = Mat2::Zero();
  Vec2 c = Vec2::Zero();
};

// Pooled GLS (or OLS) normal equations and regressor spread over a range of predictors.
Normal pooled(std::span<const SnrPredictor> group, bool gls) noexcept {
  Normal ne;
  for (const SnrPredictor& p : group) {
    ne.a += gls ? PredictorAccess::a_gls(p) : PredictorAccess::a_ols(p);
    ne.c += gls ? PredictorAccess::c_gls(p) : PredictorAccess::c_ols(p);
  }
  return ne;
}

bool spread_ok(std::span<const SnrPredictor> group) noexcept {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SnrPredictor& p : group) {
    if (p.size() == 0) continue;
    lo = std::min(lo, PredictorAccess::h2_min(p));
    hi = std::max(hi, PredictorAccess::h2_max(p));
  }
  return hi - lo > kMinRegressorSpread;
}

[[noreturn]] void throw_unidentifiable(std::span<const SnrPredictor> group, bool shared,
                                       const char* who) {
  int n = 0;
  for (const SnrPredictor& p : group) n += p.size();
  std::ostringstream os;
  os << who << ": theta = [K_dB, k#] needs measurements at >= 2 distinct ranges"
     << (shared ? " (pooled over all buoys, shared theta)" : "") << ", got " << n
     << " measurement(s)";
  if (n > 0) {
    for (const SnrPredictor& p : group) {
      if (p.size() == 0) continue;
      os << ", all at range " << std::pow(10.0, -PredictorAccess::h2_min(p) / 10.0)
         << " m from buoy (" << p.buoy().transpose() << ")";
      break;
    }
  }
  os << "; survey more ranges or use trend: fixed";
  throw Error(os.str());
}

// Theta for one solve unit (a shared group or a single predictor) and the variance matrix.
void solve_unit(std::span<SnrPredictor> unit, bool shared, const char* who) {
  const TrendMode mode = unit.front().params().trend;
  if (mode == TrendMode::fixed) {
    for (SnrPredictor& p : unit)
      PredictorAccess::set_theta(p, p.params().theta_fixed, Mat2::Zero());
    return;
  }
  const std::span<const SnrPredictor> cunit(unit.data(), unit.size());
  if (!spread_ok(cunit)) throw_unidentifiable(cunit, shared, who);
  const Normal ne = pooled(cunit, mode == TrendMode::gls);
  const Mat2 a_inv = ne.a.inverse();
  const Vec2 theta = a_inv * ne.c;
  const Mat2 cov = mode == TrendMode::gls ? a_inv : Mat2::Zero();
  for (SnrPredictor& p : unit) PredictorAccess::set_theta(p, theta, cov);
}

double unit_log_likelihood(std::span<const SnrPredictor> unit, HyperObjective objective) noexcept {
  const TrendMode mode = unit.front().params().trend;
  double n = 0.0, log_det = 0.0;
  for (const SnrPredictor& p : unit) {
    n += p.size();
    log_det += PredictorAccess::log_det(p);
  }
  if (mode == TrendMode::fixed) {
    double rss = 0.0;
    for (const SnrPredictor& p : unit)
      rss += PredictorAccess::weighted_rss(p, p.params().theta_fixed);
    return -0.5 * (n * kLog2Pi + log_det + rss);
  }
  if (!spread_ok(unit)) return -std::numeric_limits<double>::infinity();
  const Normal ne = pooled(unit, true);
  const Vec2 theta = ne.a.inverse() * ne.c;
  double rss = 0.0;
  for (const SnrPredictor& p : unit) rss += PredictorAccess::weighted_rss(p, theta);
  if (objective == HyperObjective::ml) return -0.5 * (n * kLog2Pi + log_det + rss);
  return -0.5 * ((n - 2.0) * kLog2Pi + log_det + std::log(ne.a.determinant()) + rss);
}
}  // namespace

bool PredictorAccess::refactor(SnrPredictor& p, const KrigingHyperparams& hyper) {
  p.hyper_ = hyper;
  return p.refactor_(0.0);
}

bool identifiable(std::span<const SnrPredictor> group, bool shared) noexcept {
  if (shared) return spread_ok(group);
  for (std::size_t j = 0; j < group.size(); ++j)
    if (!spread_ok(group.subspan(j, 1))) return false;
  return true;
}

void assign_theta(std::span<SnrPredictor> group, bool shared, const char* who) {
  if (group.empty()) return;
  if (shared) {
    solve_unit(group, true, who);
    return;
  }
  for (std::size_t j = 0; j < group.size(); ++j) solve_unit(group.subspan(j, 1), false, who);
}

double group_log_likelihood(std::span<const SnrPredictor> group, bool shared,
                            HyperObjective objective) noexcept {
  if (group.empty()) return 0.0;
  if (shared) return unit_log_likelihood(group, objective);
  double sum = 0.0;
  for (std::size_t j = 0; j < group.size(); ++j)
    sum += unit_log_likelihood(group.subspan(j, 1), objective);
  return sum;
}

}  // namespace detail

}  // namespace auvplan::channel
