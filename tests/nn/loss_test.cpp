// Mean squared error and its gradient.

#include "auvplan/nn/loss.hpp"

#include <gtest/gtest.h>

#include "nn/nn_test_util.hpp"
#include "support/numeric.hpp"

namespace auvplan::nn {
namespace {

TEST(MseLoss, HandValueAndGradient) {
  Eigen::MatrixXd pred(1, 4), target(1, 4);
  pred << 1.0, 2.0, 3.0, 4.0;
  target << 0.0, 2.0, 5.0, 3.0;
  Eigen::MatrixXd grad;
  // (1 + 0 + 4 + 1) / 4 = 1.5; grad = 2 (pred - target) / 4 = (0.5, 0, -1, 0.5)
  EXPECT_DOUBLE_EQ(mse_loss(pred, target, &grad), 1.5);
  Eigen::MatrixXd expected(1, 4);
  expected << 0.5, 0.0, -1.0, 0.5;
  EXPECT_EQ(grad, expected);
  EXPECT_DOUBLE_EQ(mse_loss(pred, pred, nullptr), 0.0);
}

TEST(MseLoss, GradientMatchesCentralDifferences) {
  Rng rng(4);
  const Eigen::MatrixXd target = test::random_matrix(rng, 3, 5);
  const Eigen::MatrixXd pred = test::random_matrix(rng, 3, 5);
  Eigen::MatrixXd grad;
  mse_loss(pred, target, &grad);
  const Eigen::VectorXd fd = auvplan::test::central_gradient(
      [&](const Eigen::VectorXd& p) { return mse_loss(p.reshaped(3, 5), target, nullptr); },
      pred.reshaped());
  // The loss is quadratic, so central differences have no truncation error, only rounding.
  constexpr double kQuadraticFd = 1e-8;
  EXPECT_LT(auvplan::test::rel_error(grad.reshaped(), fd), kQuadraticFd);
}

}  // namespace
}  // namespace auvplan::nn
