#pragma once
// Statistics over training seeds: the mean with its Student-t 95% confidence interval, and
// Welch's two-sided t-test of two methods' per-seed values. These decide the experiments'
// claims (experiment/report.hpp): a difference is a finding only at p < 0.05.

#include <vector>

namespace auvplan::eval {

/// P(T <= t) for Student's t with `df` > 0 degrees of freedom (df need not be an integer,
/// as Welch's is not). Exact to about 1e-12 through the regularised incomplete beta
/// function; t = +-inf gives 1 or 0.
double student_t_cdf(double t, double df);

/// The q-quantile of Student's t with `df` > 0, q in (0, 1).
double student_t_quantile(double q, double df);

/// The nearest-rank q-quantile of `values` (the ceil(q n)-th smallest, the smallest for
/// q n <= 1), q in (0, 1]; NaN for no values.
double nearest_rank_quantile(std::vector<double> values, double q);

/// Mean of the finite values, with the two-sided 95% Student-t interval
/// mean +- t_{0.975, n-1} s / sqrt(n). n counts the finite values; with n == 1 the interval
/// is the point itself, with n == 0 everything is NaN.
struct MeanInterval {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1)
  double low = 0.0, high = 0.0;
  int n = 0;
};
MeanInterval mean_interval(const std::vector<double>& values);

/// Welch's unequal-variance t-test of mean(a) - mean(b) over the finite values, two-sided.
/// `valid` is false when either side has fewer than 2 values. When both sides have zero
/// variance the test is exact: p = 1 for equal means, 0 otherwise.
struct WelchTest {
  bool valid = false;
  double t = 0.0;   // (mean_a - mean_b) / sqrt(s_a^2 / n_a + s_b^2 / n_b)
  double df = 0.0;  // Welch-Satterthwaite degrees of freedom
  double p = 1.0;   // two-sided p-value
};
WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace auvplan::eval
