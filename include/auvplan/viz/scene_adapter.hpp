#pragma once
// Builds the plain drawing views of viz from a scenario and an SNR grid.

#include <string>
#include <vector>

#include "auvplan/viz/views.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::viz {

/// The scene as viz draws it: obstacles, buoys (named from `buoy_names` where given),
/// start, target and bounds.
SceneView scene_view(const world::ScenarioParams& scenario,
                     const std::vector<std::string>& buoy_names = {});

/// A heat map over nodes x0 + j*res, y0 + i*res from a rows-are-y matrix (channel::snr_map).
HeatMap heat_map(double x0, double y0, double resolution, const Eigen::MatrixXd& values,
                 std::string label);

}  // namespace auvplan::viz
