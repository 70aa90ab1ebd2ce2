#include "auvplan/rl/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "support/byte_stream.hpp"

namespace auvplan::rl {
namespace {

// Transition number i carries its number in every field, so a sampled column
// tells which transition it came from and whether its fields stayed together.
void add_numbered(ReplayBuffer& rb, int i) {
  Eigen::VectorXf obs(rb.observation_size()), next(rb.observation_size()), act(rb.action_size());
  for (Eigen::Index r = 0; r < obs.size(); ++r) {
    obs(r) = static_cast<float>(i) + 0.25f * static_cast<float>(r);
    next(r) = obs(r) + 1.0f;
  }
  for (Eigen::Index r = 0; r < act.size(); ++r)
    act(r) = -static_cast<float>(i) - 0.5f * static_cast<float>(r);
  rb.add(obs, act, static_cast<double>(i), next, i % 3 == 0);
}

// Checks that column j of the batch is transition number `i` in every field.
void expect_column_is(const Batch& b, Eigen::Index j, int i) {
  for (Eigen::Index r = 0; r < b.obs.rows(); ++r) {
    EXPECT_EQ(b.obs(r, j), static_cast<float>(i) + 0.25f * static_cast<float>(r));
    EXPECT_EQ(b.next_obs(r, j), b.obs(r, j) + 1.0f);
  }
  for (Eigen::Index r = 0; r < b.action.rows(); ++r)
    EXPECT_EQ(b.action(r, j), -static_cast<float>(i) - 0.5f * static_cast<float>(r));
  EXPECT_EQ(b.done(0, j), i % 3 == 0 ? 1.0f : 0.0f);
}

TEST(ReplayBuffer, ConstructorNamesEveryBadSize) {
  try {
    ReplayBuffer rb(0, -1, 0);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("observation_size must be >= 1, got 0"), std::string::npos) << what;
    EXPECT_NE(what.find("action_size must be >= 1, got -1"), std::string::npos) << what;
    EXPECT_NE(what.find("capacity must be >= 1, got 0"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(ReplayBuffer(1, 1, 1));
}

TEST(ReplayBuffer, WraparoundDropsTheOldestAndSamplesOnlyStoredTransitions) {
  ReplayBuffer rb(3, 2, 5);
  for (int i = 0; i < 8; ++i) add_numbered(rb, i);
  EXPECT_EQ(rb.size(), 5);
  EXPECT_TRUE(rb.full());
  EXPECT_EQ(rb.total_added(), 8);
  // Transitions 5, 6, 7 overwrote slots 0, 1, 2; slot 3, the cursor, is the oldest left.
  EXPECT_EQ(rb.cursor(), 3);
  // The field views share the record storage: no copies, stride = record length 3 + 2 + 1 + 3 + 1.
  EXPECT_EQ(rb.actions().outerStride(), 10);
  EXPECT_EQ(rb.next_observations().data(), rb.observations().data() + 6);
  const std::vector<float> slot_reward = {5, 6, 7, 3, 4};
  for (Eigen::Index s = 0; s < 5; ++s) {
    EXPECT_EQ(rb.rewards()(0, s), slot_reward[static_cast<std::size_t>(s)]);
    EXPECT_EQ(rb.observations()(0, s), slot_reward[static_cast<std::size_t>(s)]);
  }

  Rng rng(11);
  Batch b;
  std::set<int> seen;
  for (int draw = 0; draw < 200; ++draw) {
    rb.sample(16, rng, b);
    ASSERT_EQ(b.size(), 16);
    for (Eigen::Index j = 0; j < 16; ++j) {
      const int i = static_cast<int>(b.reward(0, j));
      ASSERT_GE(i, 3) << "transitions 0, 1, 2 were overwritten";
      ASSERT_LE(i, 7);
      EXPECT_EQ(b.index(j), i % 5);
      expect_column_is(b, j, i);
      seen.insert(i);
    }
  }
  EXPECT_EQ(seen, (std::set<int>{3, 4, 5, 6, 7}));
}

TEST(ReplayBuffer, PartlyFilledSamplesOnlyFilledSlots) {
  ReplayBuffer rb(2, 1, 100);
  for (int i = 0; i < 7; ++i) add_numbered(rb, i);
  EXPECT_EQ(rb.size(), 7);
  EXPECT_FALSE(rb.full());
  EXPECT_EQ(rb.cursor(), 7);
  Rng rng(5);
  Batch b;
  rb.sample(1000, rng, b);
  for (Eigen::Index j = 0; j < b.size(); ++j) {
    ASSERT_LT(b.index(j), 7);
    expect_column_is(b, j, static_cast<int>(b.index(j)));
  }
}

TEST(ReplayBuffer, SampleIsDeterministicForASeedAndUsesRngBelow) {
  ReplayBuffer rb(4, 2, 37);
  for (int i = 0; i < 50; ++i) add_numbered(rb, i);
  Batch a, b, c;
  Rng r1(2024), r2(2024), r3(2025);
  rb.sample(64, r1, a);
  rb.sample(64, r2, b);
  rb.sample(64, r3, c);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.next_obs, b.next_obs);
  EXPECT_EQ(a.done, b.done);
  EXPECT_NE(a.index, c.index);
  // The documented contract: slot j is the j-th Rng::below(size()) draw.
  Rng ref(2024);
  for (Eigen::Index j = 0; j < 64; ++j)
    EXPECT_EQ(a.index(j), static_cast<std::int64_t>(ref.below(37)));
  // Both generators advanced by exactly the same draws.
  EXPECT_EQ(r1.next_u64(), r2.next_u64());
}

TEST(ReplayBuffer, SampledSlotsAreUniformByChiSquare) {
  // 50 slots after wrapping (73 adds into capacity 50), 200000 draws.
  ReplayBuffer rb(1, 1, 50);
  for (int i = 0; i < 73; ++i) add_numbered(rb, i);
  Rng rng(99);
  Batch b;
  std::vector<double> count(50, 0.0);
  for (int k = 0; k < 1000; ++k) {
    rb.sample(200, rng, b);
    for (Eigen::Index j = 0; j < b.size(); ++j) count[static_cast<std::size_t>(b.index(j))] += 1.0;
  }
  const double expected = 200000.0 / 50.0;
  double chi2 = 0.0;
  for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
  // 49 degrees of freedom: mean 49, 99.9th percentile 85.4 (Wilson-Hilferty).
  EXPECT_LT(chi2, 85.4);
  // A sampler that skipped one slot would score at least 4000 on its own.
  EXPECT_GT(*std::min_element(count.begin(), count.end()), 0.9 * expected);
}

TEST(ReplayBuffer, SaveLoadRoundTripIsBitExact) {
  ReplayBuffer rb(3, 2, 6);
  Rng data(3);
  Eigen::VectorXf obs(3), next(3), act(2);
  for (int i = 0; i < 9; ++i) {
    for (int r = 0; r < 3; ++r)
      obs(r) = static_cast<float>(data.normal()), next(r) = static_cast<float>(data.normal());
    act << static_cast<float>(data.uniform(-1, 1)), static_cast<float>(data.uniform(-1, 1));
    // Values that a text format would mangle: a denormal, -0 and a NaN payload.
    if (i == 4) obs(0) = std::numeric_limits<float>::denorm_min(), obs(1) = -0.0f;
    if (i == 5) next(2) = std::numeric_limits<float>::quiet_NaN();
    rb.add(obs, act, data.normal() * 1e3, next, i % 4 == 0);
  }
  ::auvplan::test::ByteStream ss;
  rb.save(ss);
  const std::string bytes = ss.str();

  ReplayBuffer copy(3, 2, 6);
  add_numbered(copy, 42);  // content that load() must replace
  copy.load(ss);
  EXPECT_EQ(copy.size(), rb.size());
  EXPECT_EQ(copy.cursor(), rb.cursor());
  EXPECT_EQ(copy.total_added(), rb.total_added());
  // Element by element: the views are strided, and NaN != NaN for operator==.
  auto same_bits = [](Eigen::Ref<const Eigen::MatrixXf> x, Eigen::Ref<const Eigen::MatrixXf> y) {
    if (x.rows() != y.rows() || x.cols() != y.cols()) return false;
    for (Eigen::Index c = 0; c < x.cols(); ++c)
      for (Eigen::Index r = 0; r < x.rows(); ++r)
        if (std::memcmp(&x.coeffRef(r, c), &y.coeffRef(r, c), sizeof(float)) != 0) return false;
    return true;
  };
  EXPECT_TRUE(same_bits(copy.observations(), rb.observations()));
  EXPECT_TRUE(same_bits(copy.actions(), rb.actions()));
  EXPECT_TRUE(same_bits(copy.rewards(), rb.rewards()));
  EXPECT_TRUE(same_bits(copy.next_observations(), rb.next_observations()));
  EXPECT_TRUE(same_bits(copy.dones(), rb.dones()));
  // Saving the copy reproduces the stream byte for byte.
  ::auvplan::test::ByteStream again;
  copy.save(again);
  EXPECT_EQ(again.str(), bytes);
  // Both continue identically: the next add lands in the same slot, sampling agrees.
  add_numbered(rb, 100);
  add_numbered(copy, 100);
  Rng r1(8), r2(8);
  Batch b1, b2;
  rb.sample(32, r1, b1);
  copy.sample(32, r2, b2);
  EXPECT_EQ(b1.index, b2.index);
  EXPECT_TRUE(same_bits(b1.obs, b2.obs));
  EXPECT_TRUE(same_bits(b1.next_obs, b2.next_obs));
  EXPECT_TRUE(same_bits(b1.reward, b2.reward));
}

TEST(ReplayBuffer, LoadRejectsForeignAndTruncatedStreams) {
  ReplayBuffer rb(3, 2, 6);
  for (int i = 0; i < 4; ++i) add_numbered(rb, i);
  ::auvplan::test::ByteStream ss;
  rb.save(ss);
  const std::string bytes = ss.str();

  ReplayBuffer other_capacity(3, 2, 7);
  ::auvplan::test::ByteStream s1(bytes);
  try {
    other_capacity.load(s1);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("capacity 6"), std::string::npos) << e.what();
  }

  ReplayBuffer target(3, 2, 6);
  add_numbered(target, 9);
  ::auvplan::test::ByteStream s2(bytes.substr(0, bytes.size() - 20));
  try {
    target.load(s2);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_EQ(target.size(), 0) << "a failed load leaves the buffer empty";

  ::auvplan::test::ByteStream s3(std::string(200, 'x'));
  EXPECT_THROW(target.load(s3), IoError);

  // A corrupt ring position (cursor beyond capacity) is caught before the payload.
  std::string bad = bytes;
  const std::int64_t cursor = 17;
  std::memcpy(bad.data() + 8 + 4 * 8, &cursor, sizeof cursor);
  ::auvplan::test::ByteStream s4(bad);
  EXPECT_THROW(target.load(s4), IoError);
}

TEST(ReplayBuffer, ClearEmptiesAndRefills) {
  ReplayBuffer rb(2, 1, 3);
  for (int i = 0; i < 5; ++i) add_numbered(rb, i);
  rb.clear();
  EXPECT_EQ(rb.size(), 0);
  EXPECT_EQ(rb.cursor(), 0);
  EXPECT_EQ(rb.total_added(), 0);
  add_numbered(rb, 7);
  EXPECT_EQ(rb.size(), 1);
  EXPECT_EQ(rb.rewards()(0, 0), 7.0f);
}

TEST(ReplayBuffer, SampleReusesTheBatchStorage) {
  ReplayBuffer rb(10, 4, 1000);
  for (int i = 0; i < 1000; ++i) add_numbered(rb, i);
  Rng rng(1);
  Batch b;
  rb.sample(128, rng, b);
  const float* obs = b.obs.data();
  const float* done = b.done.data();
  for (int k = 0; k < 10; ++k) rb.sample(128, rng, b);
  EXPECT_EQ(b.obs.data(), obs);
  EXPECT_EQ(b.done.data(), done);
  EXPECT_EQ(b.obs.rows(), 10);
  EXPECT_EQ(b.action.rows(), 4);
  EXPECT_EQ(b.reward.rows(), 1);
}

}  // namespace
}  // namespace auvplan::rl
