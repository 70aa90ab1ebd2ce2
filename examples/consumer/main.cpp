// Builds the paper scenario in code, drives the vehicle forward for two seconds
// and prints where it went and how far the nearest obstacle is.
#include <cstdio>

#include "auvplan/env/simulator.hpp"
#include "auvplan/world/scenario.hpp"

int main() {
  using namespace auvplan;
  env::Simulator sim(env::VehicleConfig{}, world::paper_scenario());
  for (int k = 0; k < 20; ++k) sim.step(Vec4(30.0, 0.0, 10.0, 0.0));
  const auto& x = sim.state();
  std::printf("after %d steps: x=%.3f y=%.3f z=%.3f, min clearance %.3f m\n", sim.steps(), x.eta(0),
              x.eta(1), x.eta(2), sim.clearance().min_clearance);
  // Moving forward from rest under a positive surge command must advance x.
  return x.eta(0) > 0.1 && !sim.last_step().collision ? 0 : 1;
}
