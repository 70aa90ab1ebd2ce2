#include "auvplan/eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvplan::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the incomplete beta function, evaluated by the modified Lentz
// method; converges fast for x < (a + 1) / (a + b + 2).
double beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  const auto guard = [](double v) { return std::fabs(v) < kTiny ? kTiny : v; };
  double c = 1.0, d = 1.0 / guard(1.0 - (a + b) * x / (a + 1.0));
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 / guard(1.0 + num * d);
    c = guard(1.0 + num / c);
    h *= d * c;
    // Odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 / guard(1.0 + num * d);
    c = guard(1.0 + num / c);
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return h;
}

// I_x(a, b), the regularised incomplete beta function, for a, b > 0, x in [0, 1] and
// y = 1 - x given separately, so that x close to 1 keeps its precision.
double incomplete_beta(double a, double b, double x, double y) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(y);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, y) / b;
}

}  // namespace

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || !(df > 0)) return kNaN;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2).
  const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t), t * t / (df + t * t));
  return t < 0 ? tail : 1.0 - tail;
}

double student_t_quantile(double q, double df) {
  if (!(q > 0.0 && q < 1.0) || !(df > 0)) return kNaN;
  double lo = -1.0, hi = 1.0;
  while (student_t_cdf(lo, df) > q) lo *= 2.0;
  while (student_t_cdf(hi, df) < q) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * (1.0 + std::fabs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

struct Moments {
  double mean = kNaN, var = kNaN;
  int n = 0;
};

Moments moments(const std::vector<double>& values) {
  Moments m;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++m.n;
  if (m.n == 0) return m;
  m.mean = sum / m.n;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
  m.var = m.n > 1 ? ss / (m.n - 1) : 0.0;
  return m;
}

}  // namespace

MeanInterval mean_interval(const std::vector<double>& values) {
  const Moments m = moments(values);
  MeanInterval r;
  r.n = m.n;
  r.mean = m.mean;
  r.std = m.n > 1 ? std::sqrt(m.var) : (m.n == 1 ? 0.0 : kNaN);
  if (m.n < 2) {
    r.low = r.high = m.mean;
    return r;
  }
  const double half = student_t_quantile(0.975, m.n - 1) * r.std / std::sqrt(double(m.n));
  r.low = m.mean - half;
  r.high = m.mean + half;
  return r;
}

WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments x = moments(a), y = moments(b);
  WelchTest w;
  if (x.n < 2 || y.n < 2) return w;
  w.valid = true;
  const double va = x.var / x.n, vb = y.var / y.n, se2 = va + vb;
  const double diff = x.mean - y.mean;
  if (se2 == 0.0) {
    w.t = diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    w.df = x.n + y.n - 2.0;
    w.p = diff == 0.0 ? 1.0 : 0.0;
    return w;
  }
  w.t = diff / std::sqrt(se2);
  w.df = se2 * se2 / (va * va / (x.n - 1) + vb * vb / (y.n - 1));
  w.p = 2.0 * student_t_cdf(-std::fabs(w.t), w.df);
  return w;
}

double nearest_rank_quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

}  // namespace auvplan::eval
