// Adam against hand-computed steps, clipping, state restore and validation.

#include "auvplan/nn/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/nn/soft_update.hpp"
#include "nn/nn_test_util.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::nn {
namespace {

using Eigen::VectorXd;
using Eigen::VectorXf;

// Two steps by hand, lr = 0.1, beta1 = 0.9, beta2 = 0.999, eps = 1e-8, p0 = (1, -2).
// Step 1, g = (0.5, -1):
//   m = (1 - b1) g = (0.05, -0.1);  v = (1 - b2) g^2 = (0.00025, 0.001)
//   mhat = m / (1 - 0.9) = (0.5, -1);  vhat = v / (1 - 0.999) = (0.25, 1)
//   p -= 0.1 mhat / (sqrt(vhat) + eps) = 0.1 (0.5 / 0.50000001, -1 / 1.00000001)
//     -> p = (1 - 0.099999998, -2 + 0.099999999) = (0.900000002, -1.900000001)
// Step 2, g = (0.1, 0.2):
//   m = 0.9 (0.05, -0.1) + 0.1 (0.1, 0.2) = (0.055, -0.07)
//   v = 0.999 (0.00025, 0.001) + 0.001 (0.01, 0.04) = (0.00025975, 0.001039)
//   mhat = m / (1 - 0.81) = (0.289473684211, -0.368421052632)
//   vhat = v / (1 - 0.998001) = (0.129939969985, 0.519759879940)
//   sqrt(vhat) = (0.360471871281, 0.720943742562)
//   step = 0.1 mhat / (sqrt(vhat) + eps) = (0.0803040956153, -0.0511026070095)
//     -> p = (0.819695906384652, -1.84889739399049)
TEST(Adam, TwoStepsMatchTheHandComputedExample) {
  AdamParams hp;
  hp.lr = 0.1;
  AdamD adam(hp, 2);
  VectorXd p(2);
  p << 1.0, -2.0;
  adam.step(p, VectorXd((VectorXd(2) << 0.5, -1.0).finished()));
  EXPECT_NEAR(p[0], 0.900000002, auvplan::test::tol::kDouble);
  EXPECT_NEAR(p[1], -1.900000001, auvplan::test::tol::kDouble);
  EXPECT_NEAR(adam.first_moment()[0], 0.05, auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(adam.second_moment()[1], 0.001, auvplan::test::tol::kRoundoff);
  adam.step(p, VectorXd((VectorXd(2) << 0.1, 0.2).finished()));
  EXPECT_NEAR(adam.first_moment()[0], 0.055, auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(adam.first_moment()[1], -0.07, auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(adam.second_moment()[0], 0.00025975, auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(adam.second_moment()[1], 0.001039, auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(p[0], 0.819695906384652, auvplan::test::tol::kDouble);
  EXPECT_NEAR(p[1], -1.84889739399049, auvplan::test::tol::kDouble);
  EXPECT_EQ(adam.step_count(), 2);

  // The float optimiser follows to float precision.
  Adam adam_f(hp, 2);
  VectorXf pf(2);
  pf << 1.0f, -2.0f;
  adam_f.step(pf, VectorXf((VectorXf(2) << 0.5f, -1.0f).finished()));
  adam_f.step(pf, VectorXf((VectorXf(2) << 0.1f, 0.2f).finished()));
  EXPECT_NEAR(pf[0], 0.819695906384652, auvplan::test::tol::kFloatRelative);
  EXPECT_NEAR(pf[1], -1.84889739399049, auvplan::test::tol::kFloatRelative);
}

TEST(Adam, FirstStepMovesEveryParameterByLrAgainstItsGradientSign) {
  // With m = (1 - b1) g and v = (1 - b2) g^2, mhat / sqrt(vhat) = sign(g) whatever |g|.
  AdamParams hp;
  hp.lr = 0.01;
  hp.eps = 1e-12;
  Rng rng(1);
  const VectorXd g = test::random_matrix(rng, 3000, 1, -5, 5);  // spans several blocks
  VectorXd p = VectorXd::Zero(3000);
  AdamD adam(hp, 3000);
  adam.step(p, g);
  for (Eigen::Index i = 0; i < g.size(); ++i)
    ASSERT_NEAR(p[i], -0.01 * (g[i] > 0 ? 1 : -1), auvplan::test::tol::kDoubleLoose) << i;
}

TEST(Adam, ClippingScalesTheGradientToTheMaximumNorm) {
  AdamParams hp;
  hp.lr = 0.1;
  hp.max_grad_norm = 1.0;
  AdamD clipped(hp, 2);
  hp.max_grad_norm = 0.0;
  AdamD plain(hp, 2);
  VectorXd p1 = VectorXd::Zero(2), p2 = VectorXd::Zero(2);
  const VectorXd g = (VectorXd(2) << 3.0, 4.0).finished();  // norm 5
  const AdamStepResult r = clipped.step(p1, g);
  EXPECT_DOUBLE_EQ(r.grad_norm, 5.0);
  EXPECT_NEAR(r.clip_scale, 1.0 / (5.0 + 1e-6), auvplan::test::tol::kRoundoff);
  // m holds (1 - b1) * the clipped gradient (0.6, 0.8).
  EXPECT_NEAR(clipped.first_moment()[0], 0.1 * 3.0 / (5.0 + 1e-6), auvplan::test::tol::kRoundoff);
  EXPECT_NEAR(clipped.first_moment()[1], 0.1 * 4.0 / (5.0 + 1e-6), auvplan::test::tol::kRoundoff);
  const AdamStepResult r2 = plain.step(p2, g);
  EXPECT_EQ(r2.grad_norm, -1.0);
  EXPECT_EQ(r2.clip_scale, 1.0);
  EXPECT_NEAR(plain.first_moment()[0], 0.3, auvplan::test::tol::kRoundoff);
  // A gradient already inside the ball is left alone.
  AdamParams loose = hp;
  loose.max_grad_norm = 10.0;
  AdamD inside(loose, 2);
  VectorXd p3 = VectorXd::Zero(2);
  EXPECT_EQ(inside.step(p3, g).clip_scale, 1.0);
  EXPECT_NEAR(inside.first_moment()[1], 0.4, auvplan::test::tol::kRoundoff);
}

TEST(Adam, RestoredStateContinuesIdentically) {
  AdamParams hp;
  Rng rng(2);
  AdamD a(hp, 50);
  VectorXd pa = test::random_matrix(rng, 50, 1);
  for (int i = 0; i < 3; ++i) a.step(pa, test::random_matrix(rng, 50, 1));
  AdamD b(hp, 50);
  b.set_state(a.first_moment(), a.second_moment(), a.step_count());
  VectorXd pb = pa;
  const VectorXd g = test::random_matrix(rng, 50, 1);
  a.step(pa, g);
  b.step(pb, g);
  EXPECT_EQ(pa, pb);
  a.reset();
  EXPECT_EQ(a.step_count(), 0);
  EXPECT_EQ(a.first_moment().squaredNorm(), 0.0);
}

TEST(Adam, FusedSoftUpdateEqualsStepThenSoftUpdate) {
  Rng rng(3);
  const Eigen::Index n = 2500;  // not a multiple of the internal block
  const VectorXf p0 = test::random_matrix<float>(rng, n, 1),
                 t0 = test::random_matrix<float>(rng, n, 1);
  const VectorXf g1 = test::random_matrix<float>(rng, n, 1),
                 g2 = test::random_matrix<float>(rng, n, 1);
  AdamParams hp;
  hp.max_grad_norm = 5.0;  // clipping active: the norm of g is about 29
  Adam sequential(hp, n), fused(hp, n);
  VectorXf ps = p0, ts = t0, pf = p0, tf = t0;
  for (const VectorXf* g : {&g1, &g2}) {
    sequential.step(ps, *g);
    soft_update(ts, ps, 0.05);
    fused.step_and_soft_update(pf, *g, tf, 0.05);
  }
  EXPECT_EQ(pf, ps);
  EXPECT_EQ(tf, ts);
  EXPECT_EQ(fused.first_moment(), sequential.first_moment());
  EXPECT_NE(tf, t0);
}

TEST(Adam, ValidateListsEveryBadField) {
  AdamParams bad;
  bad.lr = 0.0;
  bad.beta1 = 1.0;
  bad.beta2 = -0.1;
  bad.eps = 0.0;
  bad.max_grad_norm = -1.0;
  const Issues issues = validate(bad);
  ASSERT_EQ(issues.size(), 5u);
  EXPECT_EQ(issues[0].path, "lr");
  EXPECT_EQ(issues[0].message, "must be in (0, 1], got 0");
  EXPECT_EQ(issues[1].path, "beta1");
  EXPECT_EQ(issues[2].path, "beta2");
  EXPECT_EQ(issues[3].path, "eps");
  EXPECT_EQ(issues[4].path, "max_grad_norm");
  EXPECT_EQ(issues[4].message, "must be >= 0, got -1");
  EXPECT_TRUE(validate(AdamParams{}).empty());
  EXPECT_THROW(Adam(bad, 3), ConfigError);
}

}  // namespace
}  // namespace auvplan::nn
