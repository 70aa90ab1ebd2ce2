// The channel's hot paths within their preallocated capacity allocate nothing, counted with
// tests/support/alloc_counter.hpp (operator new and the C allocators, so Eigen too).

#include <gtest/gtest.h>

#include <vector>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/channel/snr_predictor.hpp"
#include "support/alloc_counter.hpp"

namespace {
std::vector<double>* g_escape = nullptr;  // an allocation the optimiser cannot elide
}  // namespace

namespace auvplan::channel {
namespace {

TEST(NoAllocation, CounterSeesOrdinaryAllocations) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  test::AllocationCounter counter;
  g_escape = new std::vector<double>(16);  // operator new: the object and its buffer
  const std::size_t after_new = counter.count();
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(100);  // Eigen's aligned_malloc
  EXPECT_GE(after_new, 2u);
  EXPECT_GE(counter.count() - after_new, 1u);
  EXPECT_EQ(v.size() + static_cast<Eigen::Index>(g_escape->size()), 116);
  delete g_escape;
  g_escape = nullptr;
}

TEST(NoAllocation, ChannelAndPredictorsWithinCapacityDoNotAllocate) {
  if (!test::kCountsAllocations) GTEST_SKIP() << test::kNoAllocationCounting;
  const std::vector<Vec3> buoys = {Vec3(5, 2, 0), Vec3(4, 7.5, 0), Vec3(10, 9.5, 0)};
  const Channel ch(ChannelParams{}, buoys, 1);
  Rng rng(2);
  std::vector<SnrMeasurement> survey;
  for (int i = 0; i < 40; ++i) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    for (int j = 0; j < 3; ++j) survey.push_back({j, x, ch.true_snr_db(x, j, &rng)});
  }
  MultiBuoyPredictor multi(PredictorParams{}, buoys, 128);
  multi.fit(survey);
  SnrPredictor single(PredictorParams{}, buoys[0], 128);
  std::vector<Vec3> pos;
  std::vector<double> snr;
  for (const SnrMeasurement& m : survey)
    if (m.buoy == 0) {
      pos.push_back(m.pos);
      snr.push_back(m.snr_db);
    }
  single.fit(pos, snr);
  SnrPredictorWorkspace ws = single.make_workspace();
  double out[3];
  double sink = 0.0;

  test::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    const Vec3 x(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
    for (int j = 0; j < 3; ++j) {
      const double y = ch.true_snr_db(x, j, &rng);
      multi.add_measurement(j, x, y);
    }
    single.add_measurement(x, ch.true_snr_db(x, 0, &rng));
    sink += single.predict_mean(x) + single.predict(x).variance_db2 + single.predict(x, ws).mean_db;
    sink += multi.predict_max(x).snr_db;
    multi.predict_all(x, out);
    sink += out[2];
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(multi.predictor(0).size(), 90);
  EXPECT_EQ(single.diagnostics().reallocations, 0);
}

}  // namespace
}  // namespace auvplan::channel
