#include "auvplan/runs/replay_figures.hpp"

#include <sstream>

#include "auvplan/channel/snr_map.hpp"
#include "auvplan/viz/scene_adapter.hpp"

namespace auvplan::runs {

viz::HeatMap replay_heat_map(const world::ScenarioParams& scenario,
                             const channel::MultiBuoyPredictor& predictor) {
  const auto& b = scenario.bounds;
  channel::GridSpec grid;
  grid.x_min = b.min.x(), grid.x_max = b.max.x(), grid.y_min = b.min.y(), grid.y_max = b.max.y();
  grid.z = scenario.target.position.z();
  grid.resolution = 0.1;
  std::ostringstream label;
  label << "predicted SNR_max at z = " << grid.z << " m [dB]";
  return viz::heat_map(grid.x_min, grid.y_min, grid.resolution, channel::snr_map(grid, predictor),
                       label.str());
}

}  // namespace auvplan::runs
