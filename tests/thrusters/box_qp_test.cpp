// Tests of the internal active-set box-QP solver against brute-force enumeration.

#include "thrusters/box_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::thrusters::detail {
namespace {

double q(const Mat6& g, const Vec6& c, const Vec6& x) { return 0.5 * x.dot(g * x) - c.dot(x); }

// Every one of the 3^6 assignments (free, at lo, at hi) gives a candidate: solve for
// the free variables with the others fixed; the best feasible candidate is the optimum
// (the optimum's own assignment is among them).
Vec6 brute_force(const Mat6& g, const Vec6& c, const Vec6& lo, const Vec6& hi) {
  double best = std::numeric_limits<double>::infinity();
  Vec6 best_x = Vec6::Zero();
  for (int code = 0; code < 729; ++code) {
    int state[6];
    for (int i = 0, k = code; i < 6; ++i, k /= 3) state[i] = k % 3;
    Vec6 x = Vec6::Zero();
    for (int i = 0; i < 6; ++i) x(i) = state[i] == 1 ? lo(i) : state[i] == 2 ? hi(i) : 0.0;
    Mat6 k = g;
    Vec6 rhs = c - g * x;
    for (int i = 0; i < 6; ++i) {
      if (state[i] == 0) continue;
      k.row(i).setZero();
      k.col(i).setZero();
      k(i, i) = 1.0;
      rhs(i) = 0.0;
    }
    x += Eigen::LLT<Mat6>(k).solve(rhs);
    if (((x - lo).array() < -1e-12).any() || ((x - hi).array() > 1e-12).any()) continue;
    const double v = q(g, c, x);
    if (v < best) {
      best = v;
      best_x = x;
    }
  }
  return best_x;
}

TEST(BoxQp, MatchesBruteForceOnRandomProblems) {
  Rng rng(99);
  int max_iter = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Mat6 b;
    for (int i = 0; i < 36; ++i) b(i) = rng.normal();
    const Mat6 g = b * b.transpose() + 0.1 * Mat6::Identity();
    Vec6 c, lo, hi;
    for (int i = 0; i < 6; ++i) {
      c(i) = rng.normal(0.0, 10.0);
      lo(i) = rng.uniform(-3.0, 0.0);
      hi(i) = rng.uniform(0.1, 3.0);
    }
    Vec6 x = Vec6::Zero();
    const BoxQpResult r = solve_box_qp(g, c, lo, hi, x, 100);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    const Vec6 ref = brute_force(g, c, lo, hi);
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), test::tol::kAccumulated) << "trial " << trial;
    EXPECT_TRUE(((x - lo).array() >= 0).all() && ((hi - x).array() >= 0).all());
    for (int i = 0; i < 6; ++i) {
      const BoundState state = r.bound[static_cast<std::size_t>(i)];
      if (state == BoundState::lower) {
        EXPECT_EQ(x(i), lo(i));
      } else if (state == BoundState::upper) {
        EXPECT_EQ(x(i), hi(i));
      }
    }
    max_iter = std::max(max_iter, r.iterations);
  }
  EXPECT_LE(max_iter, 30);
}

TEST(BoxQp, InteriorOptimumInOneIteration) {
  const Mat6 g = 2.0 * Mat6::Identity();
  const Vec6 c = Vec6::Constant(1.0);  // optimum 0.5 everywhere
  Vec6 x = Vec6::Constant(-0.9);
  const BoxQpResult r = solve_box_qp(g, c, Vec6::Constant(-1), Vec6::Constant(1), x, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((x - Vec6::Constant(0.5)).cwiseAbs().maxCoeff(), test::tol::kRoundoff);
}

TEST(BoxQp, WarmStartOutsideBoxIsClippedAndReleasedWhenWrong) {
  // Diagonal problem: the answer is clamp(c_i / g_ii). Starting on the wrong bound forces releases.
  Mat6 g = Mat6::Zero();
  g.diagonal() << 1, 2, 3, 4, 5, 6;
  const Vec6 c(5, -5, 0.3, -0.3, 100, 0);
  const Vec6 lo = Vec6::Constant(-1), hi = Vec6::Constant(1);
  Vec6 x(-10, 10, -10, 10, -10, 10);
  const BoxQpResult r = solve_box_qp(g, c, lo, hi, x, 100);
  EXPECT_TRUE(r.converged);
  const Vec6 expected(1, -1, 0.1, -0.075, 1, 0);
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), test::tol::kRoundoff) << x.transpose();
}

TEST(BoxQp, IterationCapIsReported) {
  Mat6 g = Mat6::Zero();
  g.diagonal() << 1, 2, 3, 4, 5, 6;
  const Vec6 c(5, -5, 0.3, -0.3, 100, 0);
  Vec6 x(-10, 10, -10, 10, -10, 10);
  const BoxQpResult r = solve_box_qp(g, c, Vec6::Constant(-1), Vec6::Constant(1), x, 1);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_TRUE((x.array() >= -1).all() && (x.array() <= 1).all());
}

}  // namespace
}  // namespace auvplan::thrusters::detail
