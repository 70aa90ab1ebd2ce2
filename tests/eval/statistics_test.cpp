#include "auvplan/eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace auvplan::eval {
namespace {

const double kPi = 3.14159265358979323846;

// Closed forms: df = 1 is Cauchy, F(t) = 1/2 + atan(t)/pi; df = 2 has F(t) = 1/2 + t / (2
// sqrt(2 + t^2)). The others were integrated numerically from the density (Simpson, 2e5
// panels after x = tan u), independently of the incomplete-beta route the library takes.
TEST(Statistics, StudentTCdfMatchesClosedFormsAndQuadrature) {
  EXPECT_NEAR(student_t_cdf(0.3, 1.0), 0.5 + std::atan(0.3) / kPi, 1e-13);
  EXPECT_NEAR(student_t_cdf(-4.0, 1.0), 0.5 + std::atan(-4.0) / kPi, 1e-13);
  EXPECT_NEAR(student_t_cdf(0.7, 2.0), 0.5 + 0.7 / (2.0 * std::sqrt(2.49)), 1e-13);
  EXPECT_NEAR(student_t_cdf(1.5, 4.0), 0.896, 1e-12);
  EXPECT_NEAR(student_t_cdf(-2.0, 7.3), 0.041970519667, 1e-11);
  EXPECT_DOUBLE_EQ(student_t_cdf(0.0, 3.0), 0.5);
  EXPECT_EQ(student_t_cdf(std::numeric_limits<double>::infinity(), 3.0), 1.0);
  EXPECT_TRUE(std::isnan(student_t_cdf(1.0, 0.0)));
}

TEST(Statistics, StudentTQuantileInvertsTheCdf) {
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), std::tan(kPi * 0.475), 1e-9);  // 12.7062...
  EXPECT_NEAR(student_t_quantile(0.975, 9.0), 2.262157162740992, 1e-9);      // the t table's 2.262
  for (double df : {1.5, 3.0, 20.0})
    for (double q : {0.01, 0.3, 0.5, 0.9, 0.999})
      EXPECT_NEAR(student_t_cdf(student_t_quantile(q, df), df), q, 1e-11) << df << " " << q;
}

TEST(Statistics, NearestRankQuantileIsTheCeilQnthSmallest) {
  const std::vector<double> v = {5, 1, 4, 2, 3, 10, 9, 8, 7, 6};  // 1..10 shuffled
  EXPECT_EQ(nearest_rank_quantile(v, 0.5), 5.0);                  // ceil(5) = 5th
  EXPECT_EQ(nearest_rank_quantile(v, 0.95), 10.0);                // ceil(9.5) = 10th
  EXPECT_EQ(nearest_rank_quantile(v, 0.91), 10.0);                // ceil(9.1) = 10th
  EXPECT_EQ(nearest_rank_quantile(v, 0.9), 9.0);                  // ceil(9) = 9th
  EXPECT_EQ(nearest_rank_quantile(v, 0.01), 1.0);                 // ceil(0.1) = 1st
  EXPECT_EQ(nearest_rank_quantile({7.5}, 0.5), 7.5);
  EXPECT_TRUE(std::isnan(nearest_rank_quantile({}, 0.5)));
}

TEST(Statistics, MeanIntervalIsTheStudentTInterval) {
  // {1, 2, 3, 4, 5}: mean 3, s = sqrt(2.5), t_{0.975, 4} = 2.776445105197793.
  const MeanInterval m = mean_interval({1, 2, 3, 4, 5, std::nan("")});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  const double half = 2.776445105197793 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(m.low, 3.0 - half, 1e-9);
  EXPECT_NEAR(m.high, 3.0 + half, 1e-9);
  const MeanInterval one = mean_interval({0.7});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.low, 0.7);
  EXPECT_EQ(one.high, 0.7);
  EXPECT_TRUE(std::isnan(mean_interval({}).mean));
}

TEST(Statistics, WelchTestByHand) {
  // a: mean 3, var 2.5; b: mean 6, var 10. se^2 = 2.5/5 + 10/5 = 2.5, t = -3 / sqrt(2.5),
  // df = 2.5^2 / (0.5^2/4 + 2^2/4) = 5.882352941..., p from the quadrature above.
  const WelchTest w = welch_t_test({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.t, -1.897366596101, 1e-11);
  EXPECT_NEAR(w.df, 100.0 / 17.0, 1e-12);
  EXPECT_NEAR(w.p, 0.107531194931, 1e-10);
  // Symmetric in its arguments up to the sign of t.
  const WelchTest r = welch_t_test({2, 4, 6, 8, 10}, {1, 2, 3, 4, 5});
  EXPECT_NEAR(r.t, -w.t, 1e-12);
  EXPECT_NEAR(r.p, w.p, 1e-12);
}

TEST(Statistics, WelchTestEdgeCases) {
  EXPECT_FALSE(welch_t_test({1.0}, {1, 2, 3}).valid);
  EXPECT_FALSE(welch_t_test({1, 2}, {std::nan(""), 3.0}).valid);
  const WelchTest same = welch_t_test({1, 1, 1}, {1, 1});
  ASSERT_TRUE(same.valid);
  EXPECT_EQ(same.p, 1.0);
  const WelchTest apart = welch_t_test({1, 1, 1}, {0, 0});
  EXPECT_EQ(apart.p, 0.0);
  EXPECT_GT(apart.t, 0.0);
  // One side constant: the test uses the other's variance alone.
  const WelchTest half = welch_t_test({1, 1, 1, 1}, {0, 1, 2, 3});
  EXPECT_NEAR(half.t, (1.0 - 1.5) / std::sqrt((5.0 / 3.0) / 4.0), 1e-12);
  EXPECT_NEAR(half.df, 3.0, 1e-12);
}

}  // namespace
}  // namespace auvplan::eval
