#include "vision/opencv_projection.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace auvplan::vision::detail {
namespace {

cv::Mat camera_matrix(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.f_px, 0.0, k.cx, 0.0, k.f_px, k.cy, 0.0, 0.0, 1.0);
}

cv::Mat distortion(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(1, 4) << k.k1, k.k2, k.p1, k.p2);
}

}  // namespace

Eigen::Matrix2Xd project_points_opencv(const StereoRig& rig, const Vec4& eta, Camera cam,
                                       const Eigen::Matrix3Xd& points_world) {
  const CameraPose pose = rig.camera_pose(eta, cam);
  cv::Mat r(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    tvec.at<double>(i) = pose.translation(i);
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = pose.rotation(i, j);
  }
  cv::Rodrigues(r, rvec);
  std::vector<cv::Point3d> object(static_cast<std::size_t>(points_world.cols()));
  for (Eigen::Index j = 0; j < points_world.cols(); ++j)
    object[static_cast<std::size_t>(j)] = {points_world(0, j), points_world(1, j),
                                           points_world(2, j)};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, rvec, tvec, camera_matrix(rig.intrinsics()),
                    distortion(rig.intrinsics()), image);
  Eigen::Matrix2Xd out(2, points_world.cols());
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    out(0, j) = image[static_cast<std::size_t>(j)].x;
    out(1, j) = image[static_cast<std::size_t>(j)].y;
  }
  return out;
}

Eigen::Matrix2Xd undistort_pixels_opencv(const CameraIntrinsics& k,
                                         const Eigen::Matrix2Xd& pixels) {
  std::vector<cv::Point2d> in(static_cast<std::size_t>(pixels.cols())), out;
  for (Eigen::Index j = 0; j < pixels.cols(); ++j)
    in[static_cast<std::size_t>(j)] = {pixels(0, j), pixels(1, j)};
  cv::undistortPoints(
      in, out, camera_matrix(k), distortion(k), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
  Eigen::Matrix2Xd result(2, pixels.cols());
  for (Eigen::Index j = 0; j < result.cols(); ++j) {
    result(0, j) = out[static_cast<std::size_t>(j)].x;
    result(1, j) = out[static_cast<std::size_t>(j)].y;
  }
  return result;
}

}  // namespace auvplan::vision::detail
