#pragma once
// OpenCV reference paths for the rig's own projection (internal; used by tests).
// Only Eigen crosses this interface, so OpenCV stays inside src/vision.

#include <Eigen/Core>

#include "auvplan/vision/stereo_rig.hpp"

namespace auvplan::vision::detail {

/// Pixels (2 x N) of world points (3 x N, inertial, m) in camera `cam` at pose
/// eta, from cv::projectPoints with rvec = Rodrigues(R), tvec = t of
/// StereoRig::camera_pose and distortion (k1, k2, p1, p2).
Eigen::Matrix2Xd project_points_opencv(const StereoRig& rig, const Vec4& eta, Camera cam,
                                       const Eigen::Matrix3Xd& points_world);

/// Undistorted normalized coordinates (2 x N) of pixels (2 x N) from
/// cv::undistortPoints (OpenCV's fixed-point iteration) run with
/// TermCriteria(COUNT | EPS, 100, 1e-14).
Eigen::Matrix2Xd undistort_pixels_opencv(const CameraIntrinsics& k, const Eigen::Matrix2Xd& pixels);

}  // namespace auvplan::vision::detail
