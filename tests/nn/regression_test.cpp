// End-to-end learning check: a 2x64 tanh MLP trained with Adam fits a smooth function.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/loss.hpp"
#include "auvplan/nn/mlp.hpp"

namespace auvplan::nn {
namespace {

using Eigen::MatrixXf;

// y = sin(x1) cos(x2) on [-2, 2]^2.
void sample(Rng& rng, MatrixXf& X, MatrixXf& Y) {
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    X(0, j) = static_cast<float>(rng.uniform(-2.0, 2.0));
    X(1, j) = static_cast<float>(rng.uniform(-2.0, 2.0));
    Y(0, j) = std::sin(X(0, j)) * std::cos(X(1, j));
  }
}

// 3000 steps of batch 64 (about 0.3 s in Release) reach a held-out MSE near 1e-4; the bound
// 5e-4 leaves room for rounding differences between compilers.
TEST(MlpRegression, FitsSinTimesCosWithAdam) {
  MlpSpec spec;
  spec.input = 2;
  spec.hidden = {64, 64};
  spec.output = 1;
  spec.hidden_act = Activation::tanh;
  spec.output_act = Activation::linear;
  Mlp net(spec, 2024);
  AdamParams hp;
  hp.lr = 1e-3;
  Adam adam(hp, net.num_parameters());

  Rng rng(7);
  MatrixXf X_test(2, 2000), Y_test(1, 2000);
  sample(rng, X_test, Y_test);
  MlpWorkspace ws, ws_test;
  auto test_mse = [&] {
    net.forward(X_test, ws_test);
    return mse_loss(ws_test.output(), Y_test, nullptr);
  };
  // Predicting 0 everywhere scores E[y^2] = E[sin^2] E[cos^2] ~ 0.26 on this square.
  const double initial = test_mse();
  EXPECT_GT(initial, 0.2);

  const int kSteps = 3000;
  MatrixXf X(2, 64), Y(1, 64), dY;
  Eigen::VectorXf grad = net.zero_gradient();
  const auto t0 = std::chrono::steady_clock::now();
  for (int step = 0; step < kSteps; ++step) {
    sample(rng, X, Y);
    net.forward(X, ws);
    mse_loss(ws.output(), Y, &dY);
    net.backward(dY, ws, &grad, nullptr);
    adam.step(net.mutable_parameters(), grad);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double final_mse = test_mse();
  RecordProperty("final_mse", std::to_string(final_mse));
  RecordProperty("train_seconds", std::to_string(seconds));
  EXPECT_LT(final_mse, 5e-4) << "after " << kSteps << " steps (" << seconds << " s)";
}

}  // namespace
}  // namespace auvplan::nn
