#pragma once
// A stereo camera rig from a calibration file in OpenCV's layout (what cv::FileStorage writes
// after cv::calibrateCamera or the calibration sample), so a file from a real vehicle's
// calibration loads as it is:
//
//   %YAML:1.0
//   image_width: 640
//   image_height: 480
//   camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
//   distortion_coefficients: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [k1, k2, p1, p2, k3]}
//   baseline_h: 0.3    # m, camera A to B (auvplan's key; a stereo calibration's |T|)
//   baseline_v: 0.2    # m, camera C to D
//
// It is read by the project's YAML front end (yaml-cpp), not by cv::FileStorage: OpenCV 4.6's
// parser hangs and throws std::length_error on some malformed files (found by fuzz_camera),
// and a reader of outside input must refuse those with one line. OpenCV's "%YAML:1.0" first
// line (YAML spells it "%YAML 1.0") is blanked; its !!opencv-matrix tags are plain YAML tags.
// Keys other than these are ignored: calibration tools write many (calibration_time,
// avg_reprojection_error, ...). OpenCV's XML layout is not read. The four cameras share these
// intrinsics (vision/camera_intrinsics.hpp): square pixels (fx = fy to 1e-3) and k3 = 0, else
// the file is refused rather than approximated.

#include <string>

#include "auvplan/vision/stereo_rig.hpp"

namespace auvplan::io {

/// The rig of the calibration text `text` (`name` for messages), starting from `base` for
/// everything the file does not set (baselines are optional, intrinsics are required).
/// Throws ConfigError naming the file, line and key: a missing camera_matrix or image size, a
/// matrix of the wrong shape, fx != fy, k3 != 0, or a rig that fails vision::validate.
vision::StereoRigParams parse_camera_file(const std::string& text, const std::string& name,
                                          const vision::StereoRigParams& base = {});

/// parse_camera_file of the file at `path` (a regular file of at most kMaxTextFileBytes).
vision::StereoRigParams load_camera_file(const std::string& path,
                                         const vision::StereoRigParams& base = {});

}  // namespace auvplan::io
