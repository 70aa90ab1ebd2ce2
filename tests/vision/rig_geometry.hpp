#pragma once
// A stereo rig's geometry seen from the test side: a point's pixel in one camera, and a
// point given in the rig frame carried to the world.

#include <Eigen/Core>
#include <cmath>

#include "auvplan/vision/stereo_rig.hpp"

namespace auvplan::test {

inline Vec2 pixel(const vision::StereoRig& rig, const Vec4& eta, vision::Camera cam,
                  const Vec3& p) {
  Eigen::Matrix3Xd out(3, 1);
  rig.project(eta, cam, p, out);
  return out.block<2, 1>(0, 0);
}

/// The world point that is `r` in the rig frame of pose eta.
inline Vec3 from_rig(const vision::StereoRig& rig, const Vec4& eta, const Vec3& r) {
  const double c = std::cos(eta(3)), s = std::sin(eta(3));
  const Vec3 b = r + Vec3(rig.params().mount_x, 0, 0);
  return Vec3(eta(0) + c * b.x() - s * b.y(), eta(1) + s * b.x() + c * b.y(), eta(2) + b.z());
}

}  // namespace auvplan::test
