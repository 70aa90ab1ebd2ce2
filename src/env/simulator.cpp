#include "auvplan/env/simulator.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::env {

namespace {
world::ScenarioParams with_hull(world::ScenarioParams s, const world::HullParams& hull) {
  s.hull = hull;
  return s;
}

}  // namespace

Issues validate(const VehicleConfig& config) {
  Issues issues = dynamics::validate(config.dynamics);
  append(issues, thrusters::validate(config.thrusters));
  IssueSink(issues).include("vehicle.hull", world::validate(config.hull));
  return issues;
}

Simulator::Simulator(const VehicleConfig& vehicle, const world::ScenarioParams& scenario)
    : scenario_(with_hull(scenario, vehicle.hull)),
      model_(vehicle.dynamics),
      allocator_(vehicle.thrusters),
      world_(scenario_.obstacles, vehicle.hull, scenario_.sensing_range),
      clearance_(world_.make_result()) {
  const Issues issues = world::validate(scenario_);
  if (!issues.empty()) throw ConfigError("scenario: " + format_issues(issues));
  reset();
}

void Simulator::reset() {
  dynamics::VehicleState s;
  s.eta = scenario_.start.eta;
  s.nu = scenario_.start.nu;
  reset(s);
}

void Simulator::reset(const dynamics::VehicleState& state) {
  state_ = state;
  steps_ = 0;
  last_ = SimStep{};
  update_contacts();
}

void Simulator::restore(const dynamics::VehicleState& state, int steps) {
  reset(state);
  steps_ = steps;
}

bool Simulator::in_bounds(const Vec3& p) const noexcept {
  return (p.array() >= scenario_.bounds.min.array()).all() &&
         (p.array() <= scenario_.bounds.max.array()).all();
}

void Simulator::update_contacts() noexcept {
  const Vec3 p = state_.eta.head<3>();
  last_.non_finite = !state_.eta.allFinite() || !state_.nu.allFinite();
  if (last_.non_finite) {
    // A NaN pose would poison FCL; report it and leave the last clearance in place.
    last_.collision = false;
    last_.out_of_bounds = true;
    return;
  }
  world_.query(p, state_.eta(3), clearance_);
  last_.collision = clearance_.collision;
  last_.out_of_bounds = !in_bounds(p);
}

const SimStep& Simulator::step(const Vec4& tau_cmd) noexcept {
  const thrusters::AllocationResult a = allocator_.allocate(tau_cmd);
  last_.tau_cmd = tau_cmd;
  last_.thrust = a.thrust;
  last_.tau = a.tau_achieved;
  last_.saturated = a.saturated;
  last_.allocation = a.status;
  // Saturation is physical: the vehicle feels H F, not the command.
  dynamics::step(model_, state_, a.tau_achieved);
  ++steps_;
  update_contacts();
  return last_;
}

}  // namespace auvplan::env
