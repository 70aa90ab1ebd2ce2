// Benchmarks of the channel module's hot paths.
//   cmake --build build-channel --target bench_channel && ./build-channel/bench/bench_channel

#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/channel/snr_predictor.hpp"

namespace {

using namespace auvplan;
using namespace auvplan::channel;

const std::vector<Vec3> kBuoys = {Vec3(5, 2, 0), Vec3(4, 7.5, 0), Vec3(10, 9.5, 0)};

Vec3 random_point(Rng& rng) {
  return Vec3(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(-3, 0));
}

// A predictor over the paper's three buoys with n measurements per buoy from the true channel.
MultiBuoyPredictor make_multi(int n, int capacity) {
  const Channel ch(ChannelParams{}, kBuoys, 1);
  Rng rng(2);
  std::vector<SnrMeasurement> s;
  for (int i = 0; i < n; ++i) {
    const Vec3 x = random_point(rng);
    for (int j = 0; j < 3; ++j) s.push_back({j, x, ch.true_snr_db(x, j, &rng)});
  }
  MultiBuoyPredictor mp(PredictorParams{}, kBuoys, capacity);
  mp.fit(s);
  return mp;
}

std::vector<Vec3> query_points(int count) {
  Rng rng(3);
  std::vector<Vec3> q;
  for (int i = 0; i < count; ++i) q.push_back(random_point(rng));
  return q;
}

// SNR_max: predict_mean for each of the 3 buoys, n measurements each.
void BM_PredictMax3Buoys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const MultiBuoyPredictor mp = make_multi(n, n);
  const std::vector<Vec3> q = query_points(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mp.predict_max(q[i++ & 1023]));
  }
}
BENCHMARK(BM_PredictMax3Buoys)->Arg(50)->Arg(200);

// Mean and variance for one buoy (one triangular solve, O(n^2)).
void BM_PredictWithVariance1Buoy(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const MultiBuoyPredictor mp = make_multi(n, n);
  const SnrPredictor& p = mp.predictor(0);
  SnrPredictorWorkspace ws = p.make_workspace();
  const std::vector<Vec3> q = query_points(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.predict(q[i++ & 1023], ws));
  }
}
BENCHMARK(BM_PredictWithVariance1Buoy)->Arg(50)->Arg(200);

// add_measurement to one buoy at n per buoy: bordered Cholesky O(n^2) plus, with shared theta,
// a refresh of all three buoys' alpha. Timed manually so the reset copy is not counted.
void BM_AddMeasurementShared3Buoys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const MultiBuoyPredictor base = make_multi(n, n + 1);
  MultiBuoyPredictor mp = base;
  const std::vector<Vec3> q = query_points(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    mp = base;  // back to n measurements (same capacity: no allocation)
    const Vec3& x = q[i++ & 1023];
    const auto t0 = std::chrono::steady_clock::now();
    mp.add_measurement(0, x, 20.0);
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
}
BENCHMARK(BM_AddMeasurementShared3Buoys)->Arg(50)->Arg(200)->UseManualTime();

void BM_AddMeasurementSingleBuoy(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const MultiBuoyPredictor m = make_multi(n, n);
  std::vector<Vec3> pos;
  std::vector<double> snr;
  for (int i = 0; i < n; ++i) {
    pos.push_back(m.predictor(0).position(i));
    snr.push_back(m.predictor(0).measurement(i));
  }
  SnrPredictor base(PredictorParams{}, kBuoys[0], n + 1);
  base.fit(pos, snr);
  SnrPredictor p = base;
  const std::vector<Vec3> q = query_points(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    p = base;
    const Vec3& x = q[i++ & 1023];
    const auto t0 = std::chrono::steady_clock::now();
    p.add_measurement(x, 20.0);
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
}
BENCHMARK(BM_AddMeasurementSingleBuoy)->Arg(50)->Arg(200)->UseManualTime();

// Eq. (2) with shadowing (256 random Fourier features) and multipath.
void BM_TrueSnr(benchmark::State& state) {
  const Channel ch(ChannelParams{}, kBuoys, 1);
  Rng rng(4);
  const std::vector<Vec3> q = query_points(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ch.true_snr_db(q[i & 1023], static_cast<int>(i % 3), &rng));
    ++i;
  }
}
BENCHMARK(BM_TrueSnr);

// REML fit of (s, L, m), one start, three buoys with n measurements each.
void BM_HyperFit3Buoys(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const MultiBuoyPredictor base = make_multi(n, n);
  HyperFitOptions o;
  o.multistarts = 1;
  for (auto _ : state) {
    MultiBuoyPredictor mp = base;
    benchmark::DoNotOptimize(mp.fit_hyperparameters(o).log_likelihood);
  }
}
BENCHMARK(BM_HyperFit3Buoys)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
