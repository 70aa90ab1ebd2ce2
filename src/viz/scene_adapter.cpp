#include "auvplan/viz/scene_adapter.hpp"

namespace auvplan::viz {

SceneView scene_view(const world::ScenarioParams& s, const std::vector<std::string>& buoy_names) {
  SceneView v;
  for (const auto& o : s.obstacles) {
    const auto& sh = o.shape;
    if (sh.kind == ShapeKind::sphere)
      v.spheres.push_back({sh.center.x(), sh.center.y(), sh.center.z(), sh.radius, o.name});
    else
      v.columns.push_back(
          {sh.center.x(), sh.center.y(), sh.center.z(), sh.radius, sh.height, o.name});
  }
  for (std::size_t j = 0; j < s.buoys.size(); ++j) {
    const std::string name = j < buoy_names.size() && !buoy_names[j].empty()
                                 ? buoy_names[j]
                                 : "B" + std::to_string(j + 1);
    v.buoys.push_back({s.buoys[j].x(), s.buoys[j].y(), s.buoys[j].z(), name});
  }
  v.start = s.start.eta.head<3>();
  v.target = s.target.position;
  v.target_tolerance = s.target.tolerance;
  v.bounds_min = s.bounds.min;
  v.bounds_max = s.bounds.max;
  v.floor_z = s.floor_z;
  v.surface_z = s.surface_z;
  return v;
}

HeatMap heat_map(double x0, double y0, double resolution, const Eigen::MatrixXd& values,
                 std::string label) {
  HeatMap h;
  h.x0 = x0;
  h.y0 = y0;
  h.x1 = x0 + resolution * static_cast<double>(values.cols() - 1);
  h.y1 = y0 + resolution * static_cast<double>(values.rows() - 1);
  h.values = values;
  h.label = std::move(label);
  return h;
}

}  // namespace auvplan::viz
