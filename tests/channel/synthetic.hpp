#pragma once
// Synthetic SNR data for the channel tests: exact Gaussian-process draws of the model the
// predictor assumes, and dense reference formulas for eqs. (3)-(5) to check the factorised code.

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "auvplan/channel/predictor_params.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/types.hpp"

// This namespace shadows auvplan::test inside auvplan::channel; the using-directive keeps the
// shared support (test::tol, test::AllocationCounter, ...) reachable as test:: from there,
// also when the module's test files are compiled as one unity translation unit.
namespace auvplan::test {}
namespace auvplan::channel::test {
using namespace auvplan::test;

struct Data {
  std::vector<Vec3> pos;
  std::vector<double> snr;
};

inline std::vector<Vec3> uniform_box(Rng& rng, int n, const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> p(static_cast<std::size_t>(n));
  for (Vec3& x : p)
    x = Vec3(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
  return p;
}

inline double h2(const Vec3& x, const Vec3& buoy, double min_range = 0.1) {
  return -10.0 * std::log10(std::max((x - buoy).norm(), min_range));
}

/// y_i = theta0 + theta1 h2_i - epsilon + s(x_i) + m N(0,1), s an exact GP draw (dense Cholesky).
inline Data gp_draw(Rng& rng, const std::vector<Vec3>& pos, const Vec3& buoy, const Vec2& theta,
                    double epsilon, const KrigingHyperparams& h) {
  const int n = static_cast<int>(pos.size());
  Eigen::MatrixXd k(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      k(i, j) = h.sigma_sh_db * h.sigma_sh_db *
                    std::exp(-(pos[i] - pos[j]).norm() / h.correlation_length) +
                (i == j ? 1e-12 : 0.0);
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z(i) = rng.normal();
  const Eigen::VectorXd f = llt.matrixL() * z;
  Data d{pos, std::vector<double>(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i)
    d.snr[i] =
        theta(0) + theta(1) * h2(pos[i], buoy) - epsilon + f(i) + h.sigma_mp_db * rng.normal();
  return d;
}

/// Dense reference of universal kriging (GLS theta) with an explicit Omega and its inverse.
struct DenseKriging {
  Eigen::MatrixXd omega_inv;
  Eigen::MatrixXd hmat;
  Eigen::VectorXd z;
  Mat2 a;
  Vec2 theta;
  double log_det = 0.0;
  double s2 = 0.0, len = 1.0, m2 = 0.0, eps = 0.0;
  Vec3 buoy;
  std::vector<Vec3> pos;

  DenseKriging(const Data& d, const Vec3& b, const KrigingHyperparams& h, double epsilon,
               double jitter)
      : s2(h.sigma_sh_db * h.sigma_sh_db),
        len(h.correlation_length),
        m2(h.sigma_mp_db * h.sigma_mp_db),
        eps(epsilon),
        buoy(b),
        pos(d.pos) {
    const int n = static_cast<int>(d.pos.size());
    Eigen::MatrixXd omega(n, n);
    hmat.resize(n, 2);
    z.resize(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        omega(i, j) =
            s2 * std::exp(-(d.pos[i] - d.pos[j]).norm() / len) + (i == j ? m2 + jitter : 0.0);
      hmat(i, 0) = 1.0;
      hmat(i, 1) = h2(d.pos[i], b);
      z(i) = d.snr[i] + epsilon;
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(omega);
    omega_inv = lu.inverse();
    log_det = std::log(lu.determinant());
    a = hmat.transpose() * omega_inv * hmat;
    theta = a.inverse() * (hmat.transpose() * omega_inv * z);
  }
  Eigen::VectorXd xi(const Vec3& x) const {
    Eigen::VectorXd v(static_cast<Eigen::Index>(pos.size()));
    for (std::size_t i = 0; i < pos.size(); ++i)
      v(static_cast<Eigen::Index>(i)) = s2 * std::exp(-(x - pos[i]).norm() / len);
    return v;
  }
  double mean(const Vec3& x) const {
    const Vec2 hx(1.0, h2(x, buoy));
    return hx.dot(theta) - eps + xi(x).dot(omega_inv * (z - hmat * theta));
  }
  double latent_variance(const Vec3& x) const {
    const Eigen::VectorXd k = xi(x);
    const Vec2 hx(1.0, h2(x, buoy));
    const Vec2 u = hx - hmat.transpose() * omega_inv * k;
    return s2 - k.dot(omega_inv * k) + u.dot(a.inverse() * u);
  }
  double reml() const {
    const double n = static_cast<double>(pos.size());
    const Eigen::VectorXd r = z - hmat * theta;
    return -0.5 * ((n - 2.0) * std::log(2.0 * std::numbers::pi) + log_det +
                   std::log(a.determinant()) + r.dot(omega_inv * r));
  }
  double ml() const {
    const double n = static_cast<double>(pos.size());
    const Eigen::VectorXd r = z - hmat * theta;
    return -0.5 * (n * std::log(2.0 * std::numbers::pi) + log_det + r.dot(omega_inv * r));
  }
};

}  // namespace auvplan::channel::test
