#pragma once
// What `auvplan replay` draws under a reproduced episode.

#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/viz/views.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::runs {

/// The predictor's SNR_max (eq. (3), dB) over the scenario's x-y bounds on the
/// plane z = target depth (the depth the vehicle travels to), in 0.1 m cells
/// (channel::snr_map), labelled "predicted SNR_max at z = <z> m [dB]". Pass the
/// predictor of the environment at the episode's end, which has learned from
/// every measurement along the path. Throws ConfigError for bounds too small
/// for a grid of at least 2 x 2 cells.
viz::HeatMap replay_heat_map(const world::ScenarioParams& scenario,
                             const channel::MultiBuoyPredictor& predictor);

}  // namespace auvplan::runs
