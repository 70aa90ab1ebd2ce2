#pragma once
// SNR maps over a horizontal grid (Fig. 9(a) of the paper): SNR_max on a plane z = const.
// The library only fills the matrix and formats CSV into a caller's stream; the io / viz
// modules own files and images.

#include <ostream>

#include <Eigen/Core>

#include "auvplan/channel/channel.hpp"
#include "auvplan/channel/multi_buoy_predictor.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::channel {

/// A regular grid on the plane z = const, in m (inertial frame). Cell (r, c) is the point
/// (x_min + c * resolution, y_min + r * resolution, z); the last column / row are the largest
/// multiples of the resolution that do not pass x_max / y_max (within 1e-9 resolution).
struct GridSpec {
  double x_min = 0.0;       // m; finite
  double x_max = 10.0;      // m; >= x_min
  double y_min = 0.0;       // m; finite
  double y_max = 10.0;      // m; >= y_min
  double z = -1.0;          // m (z up, surface 0); finite
  double resolution = 0.1;  // cell spacing, m; > 0, at most 1e7 cells in total
};

Issues validate(const GridSpec& grid, const std::string& prefix = "snr_map");
/// Number of columns (x samples) and rows (y samples) of a valid grid.
int grid_cols(const GridSpec& grid) noexcept;
int grid_rows(const GridSpec& grid) noexcept;

/// rows x cols matrix of f(point) for any callable f(const Vec3&) -> double (dB). Throws
/// ConfigError on an invalid grid.
template <class F>
Eigen::MatrixXd snr_map(const GridSpec& grid, const F& f) {
  const Issues issues = validate(grid);
  if (!issues.empty()) throw ConfigError("snr_map: " + format_issues(issues));
  const int rows = grid_rows(grid), cols = grid_cols(grid);
  Eigen::MatrixXd out(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r)
      out(r, c) =
          f(Vec3(grid.x_min + c * grid.resolution, grid.y_min + r * grid.resolution, grid.z));
  return out;
}

/// Predicted SNR_max (eq. (3), max over buoys) on the grid, dB, rows x cols.
Eigen::MatrixXd snr_map(const GridSpec& grid, const MultiBuoyPredictor& predictor);
/// True SNR_max without multipath (path loss + shadowing, max over buoys) on the grid, dB.
Eigen::MatrixXd snr_map(const GridSpec& grid, const Channel& channel);

/// Writes the map as CSV with header "x,y,z,snr_db" and one line per cell, rows of the grid
/// in order of increasing y then x. `map` must be grid_rows x grid_cols (ConfigError otherwise).
void write_snr_map_csv(std::ostream& os, const GridSpec& grid, const Eigen::MatrixXd& map);

}  // namespace auvplan::channel
