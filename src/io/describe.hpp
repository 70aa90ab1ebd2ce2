#pragma once
// describe(Visitor&, T&) for every parameter struct the YAML files hold.

#include <string>
#include <vector>

#include "auvplan/dynamics/vehicle_params.hpp"
#include "auvplan/reward/reward.hpp"
#include "auvplan/world/hull.hpp"
#include "auvplan/world/scenario.hpp"
#include "auvplan/world/scenario_generator.hpp"
#include "auvplan/world/surface_grid.hpp"
#include "io/visitor.hpp"

namespace auvplan::io::detail {

void describe(Visitor& v, dynamics::VehicleParams& p);
void describe(Visitor& v, world::HullParams& p);
void describe(Visitor& v, world::SurfaceGridParams& p);
void describe(Visitor& v, world::ScenarioParams& s, std::vector<std::string>& buoy_names);
void describe(Visitor& v, world::GeneratorParams& g);
void describe(Visitor& v, reward::RewardParams& p);

}  // namespace auvplan::io::detail

#include "auvplan/channel/channel_params.hpp"
#include "auvplan/thrusters/thruster_layout.hpp"

namespace auvplan::io::detail {
void describe(Visitor& v, channel::ChannelParams& p);
void describe(Visitor& v, thrusters::ThrusterLayout& p);
}  // namespace auvplan::io::detail

#include "auvplan/env/auv_env.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/perception/render.hpp"

namespace auvplan::io::detail {
void describe(Visitor& v, vision::StereoRigParams& p);
void describe(Visitor& v, vision::SonarParams& p);
void describe(Visitor& v, perception::WaterParams& p);
void describe(Visitor& v, perception::DetectorParams& p);
void describe(Visitor& v, channel::PredictorParams& p);
void describe(Visitor& v, env::SurveyParams& p);
/// The environment's top-level sections: env, cameras, sonar, surface_grid, predictor, survey,
/// reward.
void describe(Visitor& v, env::EnvParams& p);
}  // namespace auvplan::io::detail

#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/discrete_params.hpp"
#include "auvplan/rl/trainer.hpp"

namespace auvplan::io::detail {
void describe(Visitor& v, rl::NoiseParams& p);
void describe(Visitor& v, rl::ShapingParams& p);
void describe(Visitor& v, rl::DdpgParams& p);
void describe(Visitor& v, rl::TrainerParams& p);
void describe(Visitor& v, rl::EpsilonParams& p);
void describe(Visitor& v, rl::DqnParams& p);
void describe(Visitor& v, rl::QLearningParams& p);
}  // namespace auvplan::io::detail
