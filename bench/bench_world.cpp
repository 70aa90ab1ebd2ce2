// Timing of World queries on the paper scenario (Section IV): spheres S1, S2
// and columns C1..C5 on floor_z = -4, sensing range 5 m, default hull.
//   build-world/bench/bench_world --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/scenario_generator.hpp"
#include "auvplan/world/world.hpp"

namespace {

using auvplan::Vec3;
using namespace auvplan::world;

World paper_world() {
  const ScenarioParams s = paper_scenario();
  return World(s.obstacles, s.hull, s.sensing_range);
}

// One query at a fixed pose in the middle of the field.
void BM_QueryPaperMidField(benchmark::State& state) {
  const World w = paper_world();
  ClearanceResult r = w.make_result();
  const Vec3 p(4.0, 4.0, -2.0);
  for (auto _ : state) {
    w.query(p, 0.7, r);
    benchmark::DoNotOptimize(r.min_clearance);
  }
  state.counters["narrow_phase_calls"] = r.narrow_phase_calls;
}
BENCHMARK(BM_QueryPaperMidField);

// Queries over poses spread across the field, as an episode would make.
void BM_QueryPaperRandomPoses(benchmark::State& state) {
  const World w = paper_world();
  ClearanceResult r = w.make_result();
  auvplan::Rng rng(1);
  std::vector<std::array<double, 4>> poses(1024);
  for (auto& q : poses)
    q = {rng.uniform(-1, 11), rng.uniform(-1, 11), rng.uniform(-4, 0),
         rng.uniform(-auvplan::kPi, auvplan::kPi)};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = poses[i++ & 1023];
    w.query(Vec3(q[0], q[1], q[2]), q[3], r);
    benchmark::DoNotOptimize(r.min_clearance);
  }
}
BENCHMARK(BM_QueryPaperRandomPoses);

void BM_QueryPointPaper(benchmark::State& state) {
  const World w = paper_world();
  ClearanceResult r = w.make_result();
  const Vec3 p(4.0, 4.0, -2.0);
  for (auto _ : state) {
    w.query_point(p, r);
    benchmark::DoNotOptimize(r.min_clearance);
  }
}
BENCHMARK(BM_QueryPointPaper);

void BM_InRangePaper(benchmark::State& state) {
  const World w = paper_world();
  std::vector<std::size_t> idx(w.size());
  const Vec3 p(4.0, 4.0, -2.0);
  for (auto _ : state) benchmark::DoNotOptimize(w.in_range(p, idx));
}
BENCHMARK(BM_InRangePaper);

void BM_GenerateScenario(benchmark::State& state) {
  const GeneratorParams params;
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(generate_scenario(params, seed++).obstacles.size());
}
BENCHMARK(BM_GenerateScenario);

}  // namespace

BENCHMARK_MAIN();
