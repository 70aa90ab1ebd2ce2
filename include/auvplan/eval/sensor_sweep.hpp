#pragma once
// Fig. 10(e)-(h): what the two sensors read of one obstacle ahead as the vehicle gets
// wider. The horizontal cameras sit at the hull's sides (baseline B_H = width), so the
// parallax of (13)-(17) grows with the width at every distance; the sonar sits on the
// centre line and reads the same for every width. No learning: the sensor models alone.

#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/vision/sonar.hpp"
#include "auvplan/vision/stereo_rig.hpp"
#include "auvplan/world/surface_grid.hpp"

namespace auvplan::eval {

/// The sweep: a sphere of `obstacle_radius` straight ahead of a vehicle at the origin
/// (yaw 0), its nearest surface point `distance` ahead of the cameras' mount point, for
/// every width and every distance of the grid.
struct SensorSweepParams {
  vision::StereoRigParams cameras;  // baseline_h is replaced by each width
  vision::SonarParams sonar;
  world::SurfaceGridParams surface;
  std::vector<double> widths = {1.0, 2.0};  // m, Fig. 10's narrow and wide vehicles; 1-16, > 0
  double obstacle_radius = 0.5;             // m, > 0
  double distance_min = 0.5;                // m, from the mount point to the sphere, > 0
  double distance_max = 5.0;                // m, > distance_min
  int samples = 46;                         // distances, evenly spaced, in [2, 10000]
};

/// Every problem, paths like "widths[1]" or "distance_max" (the rig and sonar checks
/// run too, with each width as baseline_h).
Issues validate(const SensorSweepParams& p);

/// One reading of both sensors.
struct SensorReadingRow {
  double width = 0.0;        // m
  double distance = 0.0;     // m, mount point to the sphere's nearest point
  double theta_h = 0.0;      // rad, eq. (17) horizontal, max over the surface points
  double theta_v = 0.0;      // rad, eq. (17) vertical (does not depend on the width)
  double sonar_range = 0.0;  // m, max_range when nothing is in the cone
};

/// Rows width-major (all distances of widths[0], then widths[1], ...). Throws
/// ConfigError listing every issue of `p`.
std::vector<SensorReadingRow> sensor_sweep(const SensorSweepParams& p);

}  // namespace auvplan::eval
