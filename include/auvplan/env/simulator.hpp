#pragma once
// The physical half of the environment: the vehicle model (1)/(6), thrust
// allocation tau = H F with saturation (Remark 1), and hull-obstacle collision
// and clearance (Definition 1). No sensing and no reward: AuvEnv adds those.

#include <array>
#include <vector>

#include "auvplan/dynamics/vehicle_model.hpp"
#include "auvplan/thrusters/thruster_allocator.hpp"
#include "auvplan/thrusters/thruster_layout.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/world.hpp"

namespace auvplan::env {

/// The vehicle's own parameters, as a config file's `vehicle` and `thrusters` sections hold them.
struct VehicleConfig {
  dynamics::VehicleParams dynamics;
  thrusters::ThrusterLayout thrusters;
  world::HullParams hull;
};

Issues validate(const VehicleConfig& config);

/// What one simulator step did. Every field is written by Simulator::step.
struct SimStep {
  Vec4 tau_cmd = Vec4::Zero();      // commanded body wrench (N, N, N, N m)
  Vec6 thrust = Vec6::Zero();       // allocated F_1..F_6 (N), within the limits
  Vec4 tau = Vec4::Zero();          // achieved wrench H F actually applied (N, N, N, N m)
  std::array<bool, 6> saturated{};  // F_i on a limit
  thrusters::AllocationStatus allocation = thrusters::AllocationStatus::unconstrained;
  bool collision = false;      // the hull touches or penetrates an obstacle
  bool out_of_bounds = false;  // the vehicle centre left the scenario bounds
  bool non_finite = false;     // the state became NaN/Inf (numerical trouble)
};

/// Rolls the vehicle through a scenario's obstacle field. The scenario's hull is
/// replaced by the vehicle config's hull. Not thread-safe (the allocator keeps
/// scratch space); make one per thread.
class Simulator {
 public:
  /// Throws ConfigError listing every invalid field of either argument.
  Simulator(const VehicleConfig& vehicle, const world::ScenarioParams& scenario);

  /// Back to the scenario's start state; recomputes clearance.
  void reset();
  /// To an arbitrary state (the scenario stays).
  void reset(const dynamics::VehicleState& state);
  /// To a state reached after `steps` steps (resuming a saved episode).
  void restore(const dynamics::VehicleState& state, int steps);

  /// Allocates tau_cmd to the thrusters, applies the achieved wrench for one
  /// step dt, then checks collision and bounds at the new pose. Does not allocate.
  const SimStep& step(const Vec4& tau_cmd) noexcept;

  const dynamics::VehicleState& state() const noexcept { return state_; }
  const world::ClearanceResult& clearance() const noexcept { return clearance_; }
  const SimStep& last_step() const noexcept { return last_; }
  const world::ScenarioParams& scenario() const noexcept { return scenario_; }
  const world::World& world() const noexcept { return world_; }
  const dynamics::VehicleModel& model() const noexcept { return model_; }
  const thrusters::ThrusterAllocator& allocator() const noexcept { return allocator_; }
  double dt() const noexcept { return model_.params().dt; }
  /// Step count since the last reset.
  int steps() const noexcept { return steps_; }
  /// Whether a position lies inside the scenario bounds.
  bool in_bounds(const Vec3& p) const noexcept;

 private:
  void update_contacts() noexcept;

  world::ScenarioParams scenario_;
  dynamics::VehicleModel model_;
  thrusters::ThrusterAllocator allocator_;
  world::World world_;
  world::ClearanceResult clearance_;
  dynamics::VehicleState state_;
  SimStep last_;
  int steps_ = 0;
};

}  // namespace auvplan::env
