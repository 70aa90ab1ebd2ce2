// One environment step on the paper scenario: allocation, dynamics, collision
// and clearance, parallax of the obstacles in range (geometric, or from rendered pictures),
// sonar, SNR prediction for three buoys (with a measurement every sample_every steps) and
// the reward.
#include <benchmark/benchmark.h>

#include "auvplan/env/auv_env.hpp"
#include "auvplan/env/simulator.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/surface_grid.hpp"

namespace {

using namespace auvplan;

// The physical half alone (issue 2's step): allocation, dynamics, collision and clearance.
void BM_SimulatorStep(benchmark::State& state) {
  env::Simulator sim(env::VehicleConfig{}, world::paper_scenario());
  const Vec4 tau(25.0, 0.0, 0.0, 4.0);
  int k = 0;
  for (auto _ : state) {
    if (++k % 2000 == 0) sim.reset();
    benchmark::DoNotOptimize(sim.step(tau).thrust.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulatorStep)->Unit(benchmark::kMicrosecond);

// Args: 0 the geometric parallax, else cameras.source: rendered at Arg x (Arg * 3 / 4) px (the
// rig scaled), so the two run side by side (issue 15, point 5); then cameras.threads (the
// second thread needs a second core: time it without taskset); then the rendered source's
// parallax model, 0 points, 1 shapes.
void BM_EnvStep(benchmark::State& state) {
  env::EnvParams params;
  params.camera_threads = static_cast<int>(state.range(1));
  params.parallax_model =
      state.range(2) == 1 ? perception::ParallaxModel::shapes : perception::ParallaxModel::points;
  if (const int width = static_cast<int>(state.range(0)); width > 0) {
    const double scale = width / 640.0;
    params.cameras.intrinsics.width = width;
    params.cameras.intrinsics.height = width * 3 / 4;
    params.cameras.intrinsics.f_px *= scale;
    params.cameras.intrinsics.cx *= scale;
    params.cameras.intrinsics.cy *= scale;
    params.camera_source = env::CameraSource::rendered;
  }
  params.max_steps = 1 << 30;  // never truncate inside the timing loop
  params.terminate_on_collision = params.terminate_out_of_bounds = false;
  env::AuvEnv e(env::VehicleConfig{}, world::paper_scenario(), channel::ChannelParams{}, params);
  Eigen::VectorXf obs(e.observation_size()), action(4);
  e.reset(1, obs);
  long points = 0;
  for (std::size_t i = 0; i < world::paper_scenario().obstacles.size(); ++i)
    points += e.surface(i).cols();
  // A slow circle through the middle of the field keeps obstacles in view
  // without drifting away; reset every 2000 steps so the predictor stays small.
  action << 25.0f, 0.0f, 0.0f, 4.0f;
  int k = 0;
  for (auto _ : state) {
    if (++k % 2000 == 0) {
      state.PauseTiming();
      e.reset(1, obs);
      state.ResumeTiming();
    }
    e.step(action, obs);
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["surface_points"] = static_cast<double>(points);
}
BENCHMARK(BM_EnvStep)
    ->Args({0, 1, 0})
    ->Args({320, 1, 0})
    ->Args({320, 1, 1})
    ->Args({320, 2, 0})
    ->Args({640, 1, 0})
    ->Args({640, 2, 0})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
