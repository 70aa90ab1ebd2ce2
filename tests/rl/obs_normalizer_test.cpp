#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/rl/obs_normalizer.hpp"
#include "support/byte_stream.hpp"
#include "support/tolerance.hpp"

namespace auvplan::rl {
namespace {

TEST(ObsNormalizer, WelfordMatchesTwoPassStatistics) {
  ObsNormalizer n(3, true, 10.0, 1e-8);
  Rng rng(1);
  Eigen::MatrixXd xs(3, 500);
  Eigen::VectorXf o(3);
  for (int k = 0; k < 500; ++k) {
    // Large offsets relative to the spread: where a naive sum of squares loses digits.
    // Float arithmetic on purpose: GCC 12.2 at -O3 -march=native was seen to vectorise
    // `o[i] = float(double expr); xs(i, k) = o[i];` into a store of the unrounded double
    // into xs, which made the reference disagree with what the normaliser received.
    o[0] = 1e4f + static_cast<float>(rng.normal());
    o[1] = static_cast<float>(rng.uniform(-3.0, 3.0));
    o[2] = -50.0f + 0.01f * static_cast<float>(rng.normal());
    for (int i = 0; i < 3; ++i) xs(i, k) = o[i];
    n.update(o);
  }
  const Eigen::VectorXd mean = xs.rowwise().mean();
  const Eigen::VectorXd var = (xs.colwise() - mean).array().square().rowwise().mean();
  EXPECT_EQ(n.count(), 500.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(n.mean()[i], mean[i], 1e-12 * std::max(1.0, std::abs(mean[i])));
    EXPECT_NEAR(n.variance()[i], var[i], 1e-9 * var[i]);
  }
  // The map standardises: (x - mean) / sqrt(var + eps).
  Eigen::MatrixXd out(3, 500);
  n.normalize(xs, out);
  const Eigen::VectorXd m2 = out.rowwise().mean();
  const Eigen::VectorXd v2 = (out.colwise() - m2).array().square().rowwise().mean();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m2[i], 0.0, test::tol::kAccumulated);
    // The sample variance of standardised data through a sqrt of var + eps.
    constexpr double kStandardisedVarTol = 1e-6;
    EXPECT_NEAR(v2[i], var[i] / (var[i] + 1e-8),
                kStandardisedVarTol);  // eps matters for the 1e-4 variance
  }
}

TEST(ObsNormalizer, ClipsAndStartsAsMeanZeroVarianceOne) {
  ObsNormalizer n(2, true, 3.0, 1e-8);
  Eigen::MatrixXf in(2, 2), out(2, 2);
  in << 0.5f, 100.0f, -7.0f, 2.0f;
  n.normalize(in, out);  // count 0: mean 0, var 1, only the clip acts
  EXPECT_NEAR(out(0, 0), 0.5f, test::tol::kFloat);
  EXPECT_EQ(out(0, 1), 3.0f);
  EXPECT_EQ(out(1, 0), -3.0f);
  EXPECT_NEAR(out(1, 1), 2.0f, test::tol::kFloat);
  Eigen::VectorXf o(2);
  o << 1.0f, 1.0f;
  n.update(o);  // one sample is not yet statistics
  n.normalize(in, out);
  EXPECT_NEAR(out(0, 0), 0.5f, test::tol::kFloat);
}

TEST(ObsNormalizer, DisabledIsIdentityAndFrozenIgnoresUpdates) {
  ObsNormalizer off(2, false, 1.0, 1e-8);
  Eigen::MatrixXf in(2, 1), out(2, 1);
  in << 50.0f, -50.0f;
  Eigen::VectorXf o(2);
  o << 3.0f, 4.0f;
  off.update(o);
  off.normalize(in, out);
  EXPECT_EQ(out, in);
  EXPECT_EQ(off.count(), 0.0);
  ObsNormalizer n(2, true, 10.0, 1e-8);
  n.update(o);
  n.update(2 * o);
  n.set_frozen(true);
  n.update(100 * o);
  EXPECT_EQ(n.count(), 2.0);
  n.set_frozen(false);
  o[0] = std::numeric_limits<float>::quiet_NaN();
  n.update(o);  // ignored: a NaN would poison the mean for good
  EXPECT_EQ(n.count(), 2.0);
  EXPECT_TRUE(n.mean().allFinite());
}

TEST(ObsNormalizer, SetStatisticsReproducesTheSameMap) {
  ObsNormalizer a(3, true, 5.0, 1e-8);
  Rng rng(2);
  Eigen::VectorXf o(3);
  for (int k = 0; k < 37; ++k) {
    for (int i = 0; i < 3; ++i) o[i] = static_cast<float>(rng.normal(i, 0.1 + i));
    a.update(o);
  }
  ObsNormalizer b(3, true, 5.0, 1e-8);
  b.set_statistics(a.mean(), a.variance(), a.count());
  EXPECT_TRUE(b.frozen());
  Eigen::MatrixXf in = Eigen::MatrixXf::Random(3, 20) * 4.0f, x(3, 20), y(3, 20);
  a.normalize(in, x);
  b.normalize(in, y);
  EXPECT_EQ(x, y);
}

TEST(ObsNormalizer, SaveLoadRoundTripAndSizeCheck) {
  ObsNormalizer a(2, true, 10.0, 1e-8);
  Eigen::VectorXf o(2);
  for (int k = 0; k < 9; ++k) {
    o << static_cast<float>(k), static_cast<float>(k * k);
    a.update(o);
  }
  ::auvplan::test::ByteStream ss;
  a.save(ss);
  ObsNormalizer b(2, true, 10.0, 1e-8);
  b.load(ss);
  EXPECT_EQ(b.count(), a.count());
  EXPECT_EQ(b.mean(), a.mean());
  EXPECT_EQ(b.variance(), a.variance());
  ObsNormalizer c(3, true, 10.0, 1e-8);
  ::auvplan::test::ByteStream again;
  a.save(again);
  EXPECT_THROW(c.load(again), IoError);
  ::auvplan::test::ByteStream cut;
  a.save(cut);
  std::string cut_bytes = cut.str();
  ::auvplan::test::ByteStream truncated(cut_bytes.substr(0, cut_bytes.size() - 12));
  EXPECT_THROW(b.load(truncated), IoError);
}

}  // namespace
}  // namespace auvplan::rl
