// Timings of the per-step hot paths: thrust allocation and one dynamics step.
// Run: build-*/bench/bench_thrusters --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include "auvplan/dynamics/vehicle_model.hpp"
#include "auvplan/thrusters/thruster_allocator.hpp"

namespace {

using auvplan::Vec4;
using namespace auvplan::thrusters;
using namespace auvplan::dynamics;

// In-limit demand: the closed form answers it.
const Vec4 kInLimit(20.0, -10.0, 15.0, 5.0);
// Saturating demand: surge, sway, heave and yaw all beyond reach.
const Vec4 kSaturating(150.0, 80.0, 1000.0, -200.0);

void allocate(benchmark::State& state, AllocationSolver solver, const Vec4& tau) {
  ThrusterLayout layout;
  layout.solver = solver;
  ThrusterAllocator alloc(layout);
  for (auto _ : state) {
    Vec4 t = tau;
    benchmark::DoNotOptimize(t);
    AllocationResult r = alloc.allocate(t);
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = alloc.allocate(tau).iterations;
}
BENCHMARK_CAPTURE(allocate, in_limit_active_set, AllocationSolver::active_set, kInLimit);
BENCHMARK_CAPTURE(allocate, saturating_active_set, AllocationSolver::active_set, kSaturating);
BENCHMARK_CAPTURE(allocate, saturating_nlopt, AllocationSolver::nlopt, kSaturating);

void dynamics_step(benchmark::State& state, Integrator integrator) {
  VehicleParams params;
  params.integrator = integrator;
  const VehicleModel model(params);
  VehicleState s;
  s.nu << 0.5, 0.1, -0.1, 0.2;
  const Vec4 tau(20.0, -5.0, 3.0, 2.0);
  for (auto _ : state) {
    step(model, s, tau);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK_CAPTURE(dynamics_step, euler, Integrator::euler);
BENCHMARK_CAPTURE(dynamics_step, rk4, Integrator::rk4);

}  // namespace

BENCHMARK_MAIN();
