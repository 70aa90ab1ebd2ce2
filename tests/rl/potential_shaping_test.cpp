#include "auvplan/rl/potential_shaping.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "auvplan/core/rng.hpp"

namespace auvplan::rl {
namespace {

using ::testing::HasSubstr;

ShapingParams target_entries(double scale) { return {scale, {0, 1, 2}}; }

TEST(PotentialShaping, PotentialIsMinusScaleTimesTheNormOfItsEntries) {
  Eigen::VectorXf s(5);
  s << 3.0f, 4.0f, 12.0f, 100.0f, -7.0f;  // ||(3, 4, 12)|| = 13
  EXPECT_DOUBLE_EQ(shaping_potential(target_entries(70.0), s), -910.0);
  EXPECT_EQ(shaping_potential(target_entries(0.0), s), 0.0);
  Eigen::VectorXf next(5);
  next << 0.0f, 0.0f, 5.0f, 0.0f, 0.0f;
  // gamma Phi(s') - Phi(s) = 0.99 * (-350) + 910 = 563.5
  EXPECT_NEAR(shaping_bonus(target_entries(70.0), 0.99, s, next, false), 563.5, 1e-9);
  // A terminal state's potential is 0.
  EXPECT_NEAR(shaping_bonus(target_entries(70.0), 0.99, s, next, true), 910.0, 1e-9);
  EXPECT_EQ(shaping_bonus(target_entries(0.0), 0.99, s, next, false), 0.0);
}

// With scale = K1 / (1 - gamma) and a potential that is exactly the tracking error, the
// shaped reward of -K1 e' is scale (e - e'): the step's progress.
TEST(PotentialShaping, CancelsAPerStepDistanceCostIntoProgress) {
  const double k1 = 0.7, gamma = 0.99, scale = k1 / (1.0 - gamma);
  Eigen::VectorXf s(3), next(3);
  s << 6.0f, 8.0f, 0.0f;     // e = 10
  next << 6.0f, 7.5f, 0.0f;  // e' = 9.6046...
  const double e = 10.0, e_next = std::sqrt(36.0 + 56.25);
  const double shaped = -k1 * e_next + shaping_bonus(target_entries(scale), gamma, s, next, false);
  EXPECT_NEAR(shaped, scale * (e - e_next), 1e-4);
}

// Ng et al.'s invariance: the discounted shaped return of any episode is its return minus
// Phi(s_0) when it ends in a terminal state, plus gamma^T Phi(s_T) when it is cut.
TEST(PotentialShaping, ShapedReturnIsTheReturnShiftedByTheStartPotential) {
  Rng rng(11);
  const ShapingParams p = target_entries(3.5);
  for (int trial = 0; trial < 50; ++trial) {
    const int steps = 1 + static_cast<int>(rng.below(40));
    const bool terminal = trial % 2 == 0;
    const double gamma = 0.9 + 0.1 * rng.uniform();
    std::vector<Eigen::VectorXf> states;
    for (int k = 0; k <= steps; ++k) {
      Eigen::VectorXf s(4);
      for (int i = 0; i < 4; ++i) s(i) = static_cast<float>(10.0 * rng.uniform() - 5.0);
      states.push_back(s);
    }
    double plain = 0.0, shaped = 0.0, discount = 1.0;
    for (int k = 0; k < steps; ++k) {
      const double r = -rng.uniform();
      const bool last_terminal = terminal && k == steps - 1;
      plain += discount * r;
      shaped += discount * (r + shaping_bonus(p, gamma, states[k], states[k + 1], last_terminal));
      discount *= gamma;
    }
    const double expected = plain - shaping_potential(p, states.front()) +
                            (terminal ? 0.0 : discount * shaping_potential(p, states.back()));
    EXPECT_NEAR(shaped, expected, 1e-9 * (1.0 + std::abs(expected))) << "trial " << trial;
  }
}

TEST(PotentialShaping, ValidateNamesEachBadField) {
  const auto has = [](const Issues& issues, const std::string& path, const std::string& text) {
    for (const Issue& i : issues)
      if (i.path == path && i.message.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(validate(target_entries(70.0), 13, "ddpg.shaping").empty());
  EXPECT_TRUE(has(validate({-1.0, {0}}, 13, "ddpg.shaping"), "ddpg.shaping.scale", ">= 0"));
  EXPECT_TRUE(has(validate({1.0, {}}, 13, "ddpg.shaping"), "ddpg.shaping.entries", "at least one"));
  EXPECT_TRUE(
      has(validate({1.0, {0, 13}}, 13, "ddpg.shaping"), "ddpg.shaping.entries[1]", "[0, 12]"));
  EXPECT_TRUE(
      has(validate({1.0, {2, 2}}, 13, "ddpg.shaping"), "ddpg.shaping.entries[1]", "repeats"));
  EXPECT_TRUE(has(validate({1.0, {-1}}, 13, "x"), "x.entries[0]", "got -1"));
}

}  // namespace
}  // namespace auvplan::rl
