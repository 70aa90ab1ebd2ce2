#pragma once
// Small scenes for the perception tests: open water 4 m deep, the vehicle at mid depth.

#include <cmath>
#include <vector>

#include "auvplan/perception/render.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::perception::test {

inline world::ScenarioParams open_water(std::vector<ObstacleShape> shapes) {
  world::ScenarioParams s;
  s.floor_z = -4.0;
  s.surface_z = 0.0;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    s.obstacles.push_back({"O" + std::to_string(i + 1), shapes[i]});
  return s;
}

/// Water that neither absorbs nor scatters, fully diffuse light and no noise: every pixel is
/// 255 times the albedo of what it shows, so the picture is exact.
inline WaterParams clear_water() {
  WaterParams w;
  w.attenuation.setZero();
  w.backscatter.setZero();
  w.ambient = 1.0;
  w.noise_sigma = 0.0;
  return w;
}

/// World position of camera `cam`'s optical centre at pose eta.
inline Vec3 camera_world(const vision::StereoRig& rig, const Vec4& eta, vision::Camera cam) {
  const vision::CameraPose pose = rig.camera_pose(eta, cam);
  return -pose.rotation.transpose() * pose.translation;
}

/// Pixels labelled `id` in a label image, and the mean of their centres.
struct Silhouette {
  int area = 0;
  Vec2 centre = Vec2::Zero();
  int u_min = 1 << 30, u_max = -1, v_min = 1 << 30, v_max = -1;
};
inline Silhouette silhouette(const LabelImage& labels, std::uint16_t id) {
  Silhouette s;
  for (int v = 0; v < labels.height; ++v)
    for (int u = 0; u < labels.width; ++u) {
      if (labels.at(u, v) != id) continue;
      ++s.area;
      s.centre += Vec2(u + 0.5, v + 0.5);
      s.u_min = std::min(s.u_min, u), s.u_max = std::max(s.u_max, u);
      s.v_min = std::min(s.v_min, v), s.v_max = std::max(s.v_max, v);
    }
  if (s.area > 0) s.centre /= s.area;
  return s;
}

}  // namespace auvplan::perception::test
