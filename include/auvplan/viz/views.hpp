#pragma once
// What the figures draw, as plain data independent of the other modules: the
// caller copies a scenario, an episode log or a predicted SNR grid into these.
// Frame: the paper's inertial frame, z up, water surface at surface_z (0);
// lengths in m, angles in rad, SNR in dB.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::viz {

/// A spherical obstacle S(O, rho) of Definition 1.
struct SphereView {
  double x = 0.0, y = 0.0, z = 0.0;  // m, centre, inertial; finite
  double r = 1.0;                    // m, radius, > 0
  std::string name;                  // label drawn on it, e.g. "S1"; may be empty
};

/// A vertical column C(O, rho, h) standing on its base centre (x, y, base_z),
/// spanning z in [base_z, base_z + h] (core/shapes.hpp).
struct ColumnView {
  double x = 0.0, y = 0.0;  // m, axis position, inertial; finite
  double base_z = -4.0;     // m, height of the bottom disc; finite
  double r = 1.0;           // m, radius, > 0
  double h = 1.0;           // m, height, > 0
  std::string name;         // label, e.g. "C1"; may be empty
};

/// A surface buoy P_B,j of eq. (2).
struct BuoyView {
  double x = 0.0, y = 0.0, z = 0.0;  // m, inertial; finite
  std::string name;                  // label, e.g. "B1"; may be empty
};

/// A scenario as the figures see it.
struct SceneView {
  std::vector<SphereView> spheres;
  std::vector<ColumnView> columns;
  std::vector<BuoyView> buoys;
  Vec3 start = Vec3(0.0, 0.0, -3.0);         // m, initial position; finite
  Vec3 target = Vec3(10.0, 9.5, -1.0);       // m, destination; finite
  double target_tolerance = 0.5;             // m, radius of the arrival circle, >= 0
  Vec3 bounds_min = Vec3(-1.0, -1.0, -4.0);  // m, region drawn; < bounds_max per axis
  Vec3 bounds_max = Vec3(11.0, 11.0, 0.0);   // m
  double floor_z = -4.0;                     // m, sea floor drawn in side views, < surface_z
  double surface_z = 0.0;                    // m, water surface drawn in side views
};

/// Order in which obstacles are numbered for colours and the clearance columns
/// of EpisodeView: spheres first, then columns. Names default to "S<i>" and
/// "C<i>" (1-based) when empty.
std::vector<std::string> obstacle_labels(const SceneView& scene);
/// Buoy labels, "B<j>" (1-based) where a name is empty.
std::vector<std::string> buoy_labels(const SceneView& scene);

/// A scalar field over an x-y rectangle, e.g. the predicted SNR of eq. (3) at
/// the depth of travel (Fig. 9(a)). values(i, j) is the value at the node
/// (x0 + j (x1 - x0) / (nx - 1), y0 + i (y1 - y0) / (ny - 1)): ny x nx nodes,
/// row 0 at y0, column 0 at x0, bilinear between nodes. NaN marks no data.
struct HeatMap {
  double x0 = 0.0, x1 = 1.0;  // m, x of the first and last node column, x0 < x1
  double y0 = 0.0, y1 = 1.0;  // m, y of the first and last node row, y0 < y1
  Eigen::MatrixXd values;     // ny x nx, ny >= 2, nx >= 2; NaN = no data, no infinities
  std::string label = "predicted SNR [dB]";              // colour-bar label with unit
  double lo = std::numeric_limits<double>::quiet_NaN();  // colour-scale ends; NaN = the finite
  double hi = std::numeric_limits<double>::quiet_NaN();  // minimum / maximum of values
};

/// One episode, one row per step k. Non-finite entries are drawn as gaps
/// (a clearance of +inf means the obstacle is out of sensing range).
struct EpisodeView {
  std::vector<double> t;                // s (or step index), n >= 1 entries, finite, non-decreasing
  std::vector<double> x, y, z, psi;     // m, m, m, rad; n entries each
  Eigen::MatrixXd snr_db;               // n x buoys, SNR to each buoy (dB); 0 x 0 = not logged
  std::vector<std::string> buoy_names;  // one per snr_db column; empty = "B1", "B2", ...
  double snr_threshold_db = 25.0;       // dB, SNR_th drawn as a dashed line; NaN = none
  Eigen::MatrixXd clearance;            // n x obstacles, distance to each obstacle's surface (m),
                                        // +inf = out of range; 0 x 0 = not logged
  std::vector<std::string> obstacle_names;  // one per clearance column; empty = "O1", ...
  Eigen::MatrixXd tau;                      // n x 4, [tau_u, tau_v, tau_w, tau_r] (N, N, N, N m),
                                            // eq. (1); 0 x 0 = not logged
  Eigen::VectorXd snr_max_db;               // n, SNR_max of eq. (3) (dB); size 0 = row maximum
                                            // of snr_db when that is logged
  std::string name;                         // e.g. the method, shown in the figure title
};

/// A path drawn over a top view (one per method or seed).
struct PathView {
  std::string name;            // legend label
  int color_index = 0;         // entry of categorical() used when `values` is empty
  std::vector<double> x, y;    // m, equal lengths
  std::vector<double> values;  // empty, or one per point: colours the path on a colour scale
};

/// A curve for a learning-curve chart, with an optional band (e.g. the min-max
/// or +-1 std over seeds).
struct Series {
  std::string name;
  std::vector<double> x, y;              // equal lengths
  std::vector<double> band_lo, band_hi;  // both empty, or both of x's length
};

/// One group member of a bar chart: a value per category.
struct BarSeries {
  std::string name;
  std::vector<double> values;  // one per category
  std::vector<double> errors;  // empty, or one per category: half-length of the error bar, >= 0
};

/// Every problem with the scene, paths as in "spheres[1].r: must be > 0, got -1".
Issues validate(const SceneView& scene);
/// Every problem with the grid, e.g. "values: must have at least 2 x 2 nodes, got 1 x 5".
Issues validate(const HeatMap& map);
/// Every problem with the episode: n = t.size() >= 1 ("t: the episode is empty
/// (0 steps); nothing to draw"), matching lengths, column counts and names.
Issues validate(const EpisodeView& episode);

}  // namespace auvplan::viz
