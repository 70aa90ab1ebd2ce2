// Polyak target update, eqs. (32)-(33).

#include "auvplan/nn/soft_update.hpp"

#include <gtest/gtest.h>

namespace auvplan::nn {
namespace {

TEST(SoftUpdate, EndpointsAreExactAndTheMixIsAffine) {
  MlpSpec spec;
  spec.input = 3;
  spec.hidden = {8};
  spec.output = 2;
  const Mlp source(spec, 1);
  const Mlp original(spec, 2);
  Mlp target = original;

  soft_update(target, source, 0.0);
  EXPECT_EQ(target.parameters(), original.parameters());
  soft_update(target, source, 1.0);
  EXPECT_EQ(target.parameters(), source.parameters());

  target = original;
  soft_update(target, source, 0.25);
  const Eigen::VectorXf expected = 0.25f * source.parameters() + 0.75f * original.parameters();
  // One float blend of values below 1: about one FLT_EPSILON.
  constexpr float kBlendRounding = 1e-7f;
  EXPECT_LT((target.parameters() - expected).cwiseAbs().maxCoeff(), kBlendRounding);
  // Repeated updates converge geometrically: the gap shrinks by (1 - rho) each time.
  const float gap0 = (original.parameters() - source.parameters()).norm();
  for (int i = 0; i < 9; ++i) soft_update(target, source, 0.25);
  EXPECT_NEAR((target.parameters() - source.parameters()).norm(), gap0 * std::pow(0.75f, 10),
              1e-5f * gap0);
}

TEST(SoftUpdate, HandValuesOnFlatBuffers) {
  Eigen::VectorXd t(3), s(3);
  t << 1.0, 2.0, -4.0;
  s << 3.0, 0.0, 4.0;
  soft_update(t, s, 0.1);  // 0.1 s + 0.9 t
  EXPECT_DOUBLE_EQ(t[0], 0.1 * 3.0 + 0.9 * 1.0);
  EXPECT_DOUBLE_EQ(t[1], 0.9 * 2.0);
  EXPECT_DOUBLE_EQ(t[2], 0.1 * 4.0 - 0.9 * 4.0);
}

}  // namespace
}  // namespace auvplan::nn
