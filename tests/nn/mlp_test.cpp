// MlpT forward pass, layout, initialisation, float/double agreement and workspace reuse.

#include "auvplan/nn/mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "nn/nn_test_util.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::nn {
namespace {

using auvplan::test::rel_error;
using Eigen::MatrixXd;
using Eigen::MatrixXf;
using Eigen::VectorXd;
using Eigen::VectorXf;
using test::normwise_rel_error;
using test::random_matrix;

MlpSpec spec_of(int in, std::vector<int> hidden, int out, Activation hid = Activation::relu,
                Activation act_out = Activation::linear, double final_init = 3e-3) {
  MlpSpec spec;
  spec.input = in;
  spec.hidden = std::move(hidden);
  spec.output = out;
  spec.hidden_act = hid;
  spec.output_act = act_out;
  spec.final_layer_init = final_init;
  return spec;
}

double apply(Activation act, double z) {
  switch (act) {
    case Activation::relu:
      return z > 0 ? z : 0;
    case Activation::tanh:
      return std::tanh(z);
    case Activation::linear:
      return z;
  }
  return z;
}

// Reference forward with scalar loops over the documented flat layout
// (per layer: W column-major, then b).
MatrixXd naive_forward(const MlpSpec& spec, const VectorXd& p, const MatrixXd& X) {
  std::vector<int> widths{spec.input};
  widths.insert(widths.end(), spec.hidden.begin(), spec.hidden.end());
  widths.push_back(spec.output);
  MatrixXd a = X;
  Eigen::Index off = 0;
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    const int in = widths[l], out = widths[l + 1];
    const Activation act = l + 2 == widths.size() ? spec.output_act : spec.hidden_act;
    MatrixXd z(out, a.cols());
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      for (int i = 0; i < out; ++i) {
        double s = p[off + Eigen::Index(in) * out + i];                                  // b_i
        for (int k = 0; k < in; ++k) s += p[off + Eigen::Index(k) * out + i] * a(k, j);  // W(i, k)
        z(i, j) = apply(act, s);
      }
    off += Eigen::Index(in) * out + out;
    a = z;
  }
  EXPECT_EQ(off, p.size());
  return a;
}

TEST(Activation, StringsRoundTripAndUnknownIsRejected) {
  for (Activation a : {Activation::relu, Activation::tanh, Activation::linear}) {
    Activation parsed = Activation::linear;
    ASSERT_TRUE(parse_activation(to_string(a), parsed));
    EXPECT_EQ(parsed, a);
  }
  EXPECT_EQ(to_string(Activation::tanh), "tanh");
  Activation untouched = Activation::relu;
  EXPECT_FALSE(parse_activation("ReLU", untouched));
  EXPECT_FALSE(parse_activation("sigmoid", untouched));
  EXPECT_EQ(untouched, Activation::relu);
}

TEST(MlpSpec, ValidateCollectsEveryProblemWithItsPath) {
  MlpSpec bad;
  bad.input = 0;
  bad.hidden = {16, -3, 0};
  bad.output = kMaxLayerWidth + 1;
  bad.final_layer_init = 0.0;
  const Issues issues = validate(bad);
  ASSERT_EQ(issues.size(), 5u);
  EXPECT_EQ(issues[0].path, "input");
  EXPECT_EQ(issues[0].message, "must be an integer in [1, 1048576], got 0");
  EXPECT_EQ(issues[1].path, "hidden[1]");
  EXPECT_EQ(issues[1].message, "must be an integer in [1, 1048576], got -3");
  EXPECT_EQ(issues[2].path, "hidden[2]");
  EXPECT_EQ(issues[3].path, "output");
  EXPECT_EQ(issues[4].path, "final_layer_init");
  EXPECT_EQ(issues[4].message, "must be in (0, 1], got 0");
  EXPECT_TRUE(validate(MlpSpec{}).empty());
  EXPECT_TRUE(validate(spec_of(12, {256, 256}, 4)).empty());
}

TEST(Mlp, InvalidSpecThrowsConfigErrorNamingTheKey) {
  MlpSpec bad = spec_of(3, {4, 0}, 2);
  try {
    Mlp net(bad, 1);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hidden[1]: must be an integer in [1, 1048576], got 0"),
              std::string::npos)
        << e.what();
  }
}

TEST(Mlp, LayoutOffsetsAndViewsAliasTheFlatBuffer) {
  MlpD net(spec_of(3, {5}, 2), 7);
  // (5 x 3 + 5) + (2 x 5 + 2) = 32 parameters.
  ASSERT_EQ(net.num_parameters(), 32);
  ASSERT_EQ(net.num_layers(), 2);
  EXPECT_EQ(net.weight_offset(0), 0);
  EXPECT_EQ(net.bias_offset(0), 15);
  EXPECT_EQ(net.weight_offset(1), 20);
  EXPECT_EQ(net.bias_offset(1), 30);
  EXPECT_EQ(net.W(0).rows(), 5);
  EXPECT_EQ(net.W(0).cols(), 3);
  // Column-major: W(1)(1, 2) sits at 20 + 2 * 2 + 1.
  net.W(1)(1, 2) = 42.0;
  EXPECT_EQ(net.parameters()[25], 42.0);
  net.b(0)(4) = -7.0;
  EXPECT_EQ(net.parameters()[19], -7.0);
  VectorXd grad = net.zero_gradient();
  net.weight_view(grad, 1)(0, 4) = 3.0;
  net.bias_view(grad, 1)(1) = 5.0;
  EXPECT_EQ(grad[28], 3.0);
  EXPECT_EQ(grad[31], 5.0);
  EXPECT_EQ(grad.sum(), 8.0);
}

TEST(Mlp, ForwardMatchesAScalarReference) {
  for (Activation hid : {Activation::relu, Activation::tanh, Activation::linear})
    for (Activation out : {Activation::relu, Activation::tanh, Activation::linear}) {
      const MlpSpec spec = spec_of(4, {20, 18}, 17, hid, out, 0.9);
      Rng rng(3);
      const MlpD net(spec, rng);
      const MatrixXd X = random_matrix(rng, 4, 9, -2, 2);
      MlpWorkspaceD ws;
      net.forward(X, ws);
      EXPECT_LT(rel_error(ws.output(), naive_forward(spec, net.parameters(), X)),
                auvplan::test::tol::kLongChain)
          << to_string(hid) << "/" << to_string(out);
    }
}

TEST(Mlp, SeededInitIsDeterministicAndWithinTheStatedBounds) {
  const MlpSpec spec = spec_of(12, {256, 256}, 4, Activation::relu, Activation::tanh);
  const Mlp a(spec, 99), b(spec, 99), c(spec, 100);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_GT((a.parameters() - c.parameters()).cwiseAbs().maxCoeff(), 0.1f);
  // The float network is the double one rounded: values are drawn in double.
  const MlpD d(spec, 99);
  EXPECT_EQ(d.parameters().cast<float>(), a.parameters());

  const double bounds[] = {1.0 / std::sqrt(12.0), 1.0 / std::sqrt(256.0), 3e-3};
  for (int l = 0; l < 3; ++l) {
    const float bound = static_cast<float>(bounds[l]);
    const float w_max = a.W(l).cwiseAbs().maxCoeff(), b_max = a.b(l).cwiseAbs().maxCoeff();
    EXPECT_LE(w_max, bound) << "layer " << l;
    EXPECT_LE(b_max, bound) << "layer " << l;
    // Uniform on (-v, v): the extremes come close to v and the mean is near 0.
    EXPECT_GT(w_max, 0.95f * bound) << "layer " << l;
    const double n = static_cast<double>(a.W(l).size());
    EXPECT_LT(std::abs(a.W(l).cast<double>().mean()), 4.0 * bounds[l] / std::sqrt(3.0 * n))
        << "layer " << l;
  }
  // Re-initialising from an equal generator reproduces the parameters.
  Mlp e(spec, 5);
  Rng rng(99);
  e.initialize(rng);
  EXPECT_EQ(e.parameters(), a.parameters());
}

TEST(Mlp, FloatAgreesWithDoubleOnTheSameParameters) {
  for (Activation out : {Activation::linear, Activation::tanh}) {
    const MlpSpec spec =
        spec_of(12, {256, 256}, out == Activation::tanh ? 4 : 1, Activation::relu, out, 0.3);
    const Mlp f(spec, 5);
    const MlpD d = f.cast<double>();  // identical parameter values
    Rng rng(6);
    const MatrixXd X = random_matrix(rng, 12, 128, -2, 2);
    const MatrixXd R = random_matrix(rng, spec.output, 128);
    MlpWorkspace wf;
    MlpWorkspaceD wd;
    f.forward(X.cast<float>(), wf);
    d.forward(X, wd);
    EXPECT_LT(normwise_rel_error(wf.output(), wd.output()), auvplan::test::tol::kFloatRelativeLong);
    VectorXf gf = f.zero_gradient();
    VectorXd gd = d.zero_gradient();
    MatrixXf dXf;
    MatrixXd dXd;
    f.backward(R.cast<float>(), wf, &gf, &dXf);
    d.backward(R, wd, &gd, &dXd);
    EXPECT_LT(normwise_rel_error(gf, gd), auvplan::test::tol::kFloatRelativeLong);
    EXPECT_LT(normwise_rel_error(dXf, dXd), auvplan::test::tol::kFloatRelativeLong);
    for (int l = 0; l < 3; ++l)
      EXPECT_LT(normwise_rel_error(f.weight_view(gf, l), d.weight_view(gd, l)),
                auvplan::test::tol::kFloatRelativeLong);
  }
}

TEST(Mlp, InferEqualsTheMatchingForwardColumn) {
  const MlpSpec spec = spec_of(10, {256, 256}, 4, Activation::relu, Activation::tanh, 0.5);
  const Mlp net(spec, 8);
  Rng rng(9);
  const MatrixXf X = random_matrix<float>(rng, 10, 16);
  MlpWorkspace ws;
  net.forward(X, ws);
  const MatrixXf Y = ws.output();
  VectorXf y(4);
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    net.infer(X.col(j), y, ws);
    EXPECT_LT(normwise_rel_error(y, Y.col(j)), auvplan::test::tol::kFloatRelative)
        << "column " << j;
  }
  // infer leaves the forward cache alone.
  EXPECT_EQ(MatrixXf(ws.output()), Y);
  EXPECT_LT(normwise_rel_error(net.infer(VectorXf(X.col(3))), Y.col(3)),
            auvplan::test::tol::kFloatRelative);
}

TEST(Mlp, WorkspaceReuseAcrossBatchSizesGivesFreshResults) {
  const MlpSpec spec = spec_of(6, {30, 20}, 3, Activation::tanh);
  const MlpD net(spec, 10);
  Rng rng(11);
  MlpWorkspaceD shared;
  for (int batch : {5, 3, 8, 1, 8}) {
    const MatrixXd X = random_matrix(rng, 6, batch);
    const MatrixXd R = random_matrix(rng, 3, batch);
    MlpWorkspaceD fresh;
    net.forward(X, fresh);
    net.forward(X, shared);
    EXPECT_EQ(MatrixXd(shared.output()), MatrixXd(fresh.output())) << "batch " << batch;
    VectorXd g1 = net.zero_gradient(), g2 = net.zero_gradient();
    MatrixXd d1, d2;
    net.backward(R, fresh, &g1, &d1);
    net.backward(R, shared, &g2, &d2);
    EXPECT_EQ(g1, g2) << "batch " << batch;
    EXPECT_EQ(d1, d2) << "batch " << batch;
    EXPECT_EQ(shared.batch(), batch);
  }
  EXPECT_EQ(shared.capacity(), 8);
}

TEST(Mlp, ForwardOnAPreparedInputEqualsForwardOnAMatrix) {
  const MlpSpec spec = spec_of(7, {16}, 1);
  const Mlp net(spec, 12);
  Rng rng(13);
  const MatrixXf S = random_matrix<float>(rng, 4, 10), A = random_matrix<float>(rng, 3, 10);
  MatrixXf SA(7, 10);
  SA << S, A;
  MlpWorkspace w1, w2;
  net.forward(SA, w1);
  w2.prepare(net, 10);
  w2.input().topRows(4) = S;
  w2.input().bottomRows(3) = A;
  net.forward(w2);
  EXPECT_EQ(MatrixXf(w1.output()), MatrixXf(w2.output()));
}

TEST(Mlp, CastRoundTripIsWithinFloatRounding) {
  const MlpD d(spec_of(5, {9}, 2), 14);
  const MlpD back = d.cast<float>().cast<double>();
  EXPECT_EQ(back.spec(), d.spec());
  constexpr double kOneFloatRounding = 1e-7;  // one rounding to float: 2^-24 = 6e-8 relative
  EXPECT_LT(rel_error(back.parameters(), d.parameters()), kOneFloatRounding);
  EXPECT_GT(rel_error(back.parameters(), d.parameters()), 0.0);
}

}  // namespace
}  // namespace auvplan::nn
