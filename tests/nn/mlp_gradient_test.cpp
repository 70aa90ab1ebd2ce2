// Finite-difference checks of MlpT<double>::backward: every activation in hidden and output
// position, whole networks through each GEMM path (generic, thin result, matrix-vector),
// the input-row slice, and the two DDPG losses (critic MSE, actor -mean Q(s, pi(s))).

#include <gtest/gtest.h>

#include <ostream>
#include <tuple>

#include "auvplan/nn/loss.hpp"
#include "auvplan/nn/mlp.hpp"
#include "nn/nn_test_util.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::nn {

// Readable parameter names in gtest output.
void PrintTo(Activation act, std::ostream* os) { *os << to_string(act); }

namespace {

using auvplan::test::central_gradient;
using auvplan::test::rel_error;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::normwise_rel_error;
using test::random_matrix;

constexpr double kTol = 1e-6;

// Probe loss L = sum(R .* f(X)), so dL/dY = R exercises every output entry independently.
double probe_loss(const MlpD& net, const MatrixXd& X, const MatrixXd& R) {
  MlpWorkspaceD ws;
  net.forward(X, ws);
  return (ws.output().array() * R.array()).sum();
}

MlpSpec make_spec(int in, std::vector<int> hidden, int out, Activation hid, Activation act_out) {
  MlpSpec spec;
  spec.input = in;
  spec.hidden = std::move(hidden);
  spec.output = out;
  spec.hidden_act = hid;
  spec.output_act = act_out;
  // A wide final range so the last layer does not shrink every upstream gradient to ~1e-3.
  spec.final_layer_init = 0.8;
  return spec;
}

// Checks dL/dtheta and dL/dX of the probe loss against central differences.
void check_gradients(const MlpSpec& spec, int batch, std::uint64_t seed) {
  SCOPED_TRACE("in " + std::to_string(spec.input) + " out " + std::to_string(spec.output) +
               " hidden_act " + to_string(spec.hidden_act) + " output_act " +
               to_string(spec.output_act) + " batch " + std::to_string(batch));
  Rng rng(seed);
  const MlpD net(spec, rng);
  const MatrixXd X = random_matrix(rng, spec.input, batch, -1.5, 1.5);
  const MatrixXd R = random_matrix(rng, spec.output, batch);

  MlpWorkspaceD ws;
  net.forward(X, ws);
  VectorXd grad = net.zero_gradient();
  MatrixXd dX;
  net.backward(R, ws, &grad, &dX);

  const VectorXd fd_params = central_gradient(
      [&](const VectorXd& p) {
        MlpD perturbed = net;
        perturbed.set_parameters(p);
        return probe_loss(perturbed, X, R);
      },
      net.parameters());
  EXPECT_LT(rel_error(grad, fd_params), kTol);
  EXPECT_LT(normwise_rel_error(grad, fd_params), kTol);

  const VectorXd fd_input = central_gradient(
      [&](const VectorXd& x) { return probe_loss(net, x.reshaped(spec.input, batch), R); },
      X.reshaped());
  ASSERT_EQ(dX.rows(), spec.input);
  ASSERT_EQ(dX.cols(), batch);
  EXPECT_LT(rel_error(dX.reshaped(), fd_input), kTol);
  EXPECT_LT(normwise_rel_error(dX.reshaped(), fd_input), kTol);
}

class ActivationPairGradient : public ::testing::TestWithParam<std::tuple<Activation, Activation>> {
};

TEST_P(ActivationPairGradient, MatchesCentralDifferences) {
  const auto [hid, out] = GetParam();
  check_gradients(make_spec(3, {5, 4}, 2, hid, out), 6, 11);
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, ActivationPairGradient,
    ::testing::Combine(::testing::Values(Activation::relu, Activation::tanh, Activation::linear),
                       ::testing::Values(Activation::relu, Activation::tanh, Activation::linear)),
    [](const auto& param_info) {
      return to_string(std::get<0>(param_info.param)) + "_" +
             to_string(std::get<1>(param_info.param));
    });

TEST(MlpGradient, SingleLayerOfEachKind) {
  for (Activation act : {Activation::relu, Activation::tanh, Activation::linear})
    check_gradients(make_spec(4, {}, 3, Activation::relu, act), 5, 12);
}

TEST(MlpGradient, WideLayersUseTheGenericKernelPath) {
  // Every result has more than 16 rows, so no product takes the thin or GEMV route.
  check_gradients(make_spec(20, {24, 20}, 18, Activation::relu, Activation::linear), 19, 13);
}

TEST(MlpGradient, ScalarOutputAndSingleSample) {
  // One output row (critic) and one column (a single sample) go through matrix-vector code.
  check_gradients(make_spec(3, {32, 17}, 1, Activation::relu, Activation::linear), 40, 14);
  check_gradients(make_spec(6, {9, 7}, 4, Activation::tanh, Activation::tanh), 1, 15);
}

TEST(MlpGradient, DeepTanhNetwork) {
  check_gradients(make_spec(5, {8, 7, 6, 5}, 3, Activation::tanh, Activation::linear), 4, 16);
}

TEST(MlpGradient, InputRowSliceEqualsRowsOfTheFullInputGradient) {
  Rng rng(21);
  const MlpD net(make_spec(9, {12, 10}, 2, Activation::relu, Activation::linear), rng);
  const MatrixXd X = random_matrix(rng, 9, 7);
  const MatrixXd R = random_matrix(rng, 2, 7);
  MlpWorkspaceD ws;
  net.forward(X, ws);
  MatrixXd dX_full;
  net.backward(R, ws, nullptr, &dX_full);
  const VectorXd fd = central_gradient(
      [&](const VectorXd& x) { return probe_loss(net, x.reshaped(9, 7), R); }, X.reshaped());
  const MatrixXd fd_mat = fd.reshaped(9, 7);
  for (const auto& [begin, count] :
       std::vector<std::pair<int, int>>{{0, 3}, {5, 4}, {8, 1}, {0, 9}}) {
    MatrixXd slice;
    net.backward_input_rows(R, ws, begin, count, &slice);
    ASSERT_EQ(slice.rows(), count);
    ASSERT_EQ(slice.cols(), 7);
    EXPECT_LT(rel_error(slice, dX_full.middleRows(begin, count)), auvplan::test::tol::kShortChain)
        << "rows " << begin << "+" << count;
    EXPECT_LT(rel_error(slice, fd_mat.middleRows(begin, count)), kTol)
        << "rows " << begin << "+" << count;
  }
}

TEST(MlpGradient, AccumulateAddsAndOverwriteReplaces) {
  Rng rng(22);
  const MlpD net(make_spec(4, {6}, 3, Activation::tanh, Activation::linear), rng);
  const MatrixXd X = random_matrix(rng, 4, 5);
  const MatrixXd R1 = random_matrix(rng, 3, 5);
  const MatrixXd R2 = random_matrix(rng, 3, 5);
  MlpWorkspaceD ws;
  net.forward(X, ws);
  VectorXd g1 = VectorXd::Constant(net.num_parameters(), 123.0);  // garbage must be overwritten
  VectorXd g2 = net.zero_gradient();
  net.backward(R1, ws, &g1, nullptr);
  net.backward(R2, ws, &g2, nullptr);
  VectorXd sum = g1;
  net.backward(R2, ws, &sum, nullptr, GradMode::accumulate);
  // The loss is linear in R, so the accumulated gradient is the gradient for R1 + R2.
  VectorXd g12 = net.zero_gradient();
  net.backward(R1 + R2, ws, &g12, nullptr);
  EXPECT_LT(rel_error(sum, g1 + g2), auvplan::test::tol::kShortChain);
  EXPECT_LT(rel_error(sum, g12), auvplan::test::tol::kLongChain);
}

TEST(MlpGradient, SkippingParameterGradientsKeepsTheInputGradient) {
  Rng rng(23);
  const MlpD net(make_spec(5, {7, 6}, 2, Activation::relu, Activation::tanh), rng);
  const MatrixXd X = random_matrix(rng, 5, 4);
  const MatrixXd R = random_matrix(rng, 2, 4);
  MlpWorkspaceD ws;
  net.forward(X, ws);
  VectorXd g = net.zero_gradient();
  MatrixXd with, without;
  net.backward(R, ws, &g, &with);
  net.backward(R, ws, nullptr, &without);
  EXPECT_EQ(with, without);  // same arithmetic in the same order: bit-identical
  EXPECT_GT(g.norm(), 0.0);
}

// Critic loss (eq. (25)): L(w) = mean_j (Q([s_j; a_j]; w) - y_j)^2.
TEST(MlpGradient, CriticMseLossMatchesCentralDifferences) {
  Rng rng(31);
  const int obs = 5, act = 3, batch = 8;
  const MlpD critic(make_spec(obs + act, {10, 9}, 1, Activation::relu, Activation::linear), rng);
  const MatrixXd SA = random_matrix(rng, obs + act, batch);
  const MatrixXd y = random_matrix(rng, 1, batch, -2.0, 2.0);
  auto loss = [&](const MlpD& q) {
    MlpWorkspaceD ws;
    q.forward(SA, ws);
    return mse_loss(ws.output(), y, nullptr);
  };

  MlpWorkspaceD ws;
  critic.forward(SA, ws);
  MatrixXd dQ;
  mse_loss(ws.output(), y, &dQ);
  VectorXd grad = critic.zero_gradient();
  critic.backward(dQ, ws, &grad, nullptr);

  const VectorXd fd = central_gradient(
      [&](const VectorXd& p) {
        MlpD q = critic;
        q.set_parameters(p);
        return loss(q);
      },
      critic.parameters());
  EXPECT_LT(rel_error(grad, fd), kTol);
  EXPECT_LT(normwise_rel_error(grad, fd), kTol);
}

// Actor loss (eq. (29) with the sign for descent): J(theta) = -mean_j Q([s_j; pi(s_j; theta)]).
// dJ/dtheta = (dpi/dtheta)^T dQ/da with dQ/da from the critic's input-row slice and no
// critic weight gradients.
TEST(MlpGradient, ActorLossThroughTheCriticMatchesCentralDifferences) {
  Rng rng(32);
  const int obs = 6, act = 3, batch = 9;
  const MlpD actor(make_spec(obs, {11, 8}, act, Activation::relu, Activation::tanh), rng);
  const MlpD critic(make_spec(obs + act, {10, 9}, 1, Activation::relu, Activation::linear), rng);
  const MatrixXd S = random_matrix(rng, obs, batch);
  auto objective = [&](const MlpD& pi) {
    MlpWorkspaceD wa, wc;
    pi.forward(S, wa);
    wc.prepare(critic, batch);
    wc.input().topRows(obs) = S;
    wc.input().bottomRows(act) = wa.output();
    critic.forward(wc);
    return -wc.output().mean();
  };

  MlpWorkspaceD wa, wc;
  actor.forward(S, wa);
  wc.prepare(critic, batch);
  wc.input().topRows(obs) = S;
  wc.input().bottomRows(act) = wa.output();
  critic.forward(wc);
  const MatrixXd dJdQ = MatrixXd::Constant(1, batch, -1.0 / batch);
  MatrixXd dJda;
  critic.backward_input_rows(dJdQ, wc, obs, act, &dJda);
  VectorXd grad = actor.zero_gradient();
  actor.backward(dJda, wa, &grad, nullptr);

  const VectorXd fd = central_gradient(
      [&](const VectorXd& p) {
        MlpD pi = actor;
        pi.set_parameters(p);
        return objective(pi);
      },
      actor.parameters());
  EXPECT_LT(rel_error(grad, fd), kTol);
  EXPECT_LT(normwise_rel_error(grad, fd), kTol);
}

}  // namespace
}  // namespace auvplan::nn
