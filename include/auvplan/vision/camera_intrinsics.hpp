#pragma once
// Intrinsics of one camera of the binocular rig (paper Sec. III-A, Step 2): a
// pinhole with the Brown-Conrady distortion that OpenCV's cv::projectPoints uses
// (coefficients k1, k2, p1, p2; k3 = 0).

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::vision {

/// Intrinsics shared by the four cameras A, B, C, D.
///
/// Camera frame (OpenCV): x right, y down, z forward along the optical axis.
/// Pixel frame: u along x, v along y, in pixels; a pixel (u, v) is inside the
/// image when 0 <= u < width and 0 <= v < height. The paper's image centre
/// (X_o, Y_o) of eq. (10) is the principal point (cx, cy).
///
/// Defaults: a 640 x 480 camera with f = 505 px. The paper prints no
/// intrinsics; 505 px with (X_o, Y_o) = (320, 240) reproduces its experiment
/// (Sec. IV-B: pixels (278, 158) and (183, 205) give theta_A = 94.7 deg and
/// theta_B = 74.9 deg to within 0.05 deg with the signed angles of
/// parallax.hpp; the best fit is 506 px). Horizontal field of view 2 atan(320/505)
/// = 64.7 deg, vertical 50.8 deg.
struct CameraIntrinsics {
  double f_px = 505.0;  // px, focal length (square pixels), > 0
  double cx = 320.0;    // px, principal point column X_o, in (0, width)
  double cy = 240.0;    // px, principal point row Y_o, in (0, height)
  int width = 640;      // px, image width, > 0
  int height = 480;     // px, image height, > 0
  double k1 = 0.0;      // -, radial distortion coefficient of r^2, finite
  double k2 = 0.0;      // -, radial distortion coefficient of r^4, finite
  double p1 = 0.0;      // -, tangential distortion coefficient, finite
  double p2 = 0.0;      // -, tangential distortion coefficient, finite

  /// True when any distortion coefficient is nonzero.
  bool has_distortion() const noexcept { return k1 != 0.0 || k2 != 0.0 || p1 != 0.0 || p2 != 0.0; }
};

/// All problems of `k` (f_px > 0, sizes > 0, principal point strictly inside the
/// image, every value finite), paths relative to the struct ("f_px", "cx", ...).
Issues validate(const CameraIntrinsics& k);

/// Distortion of normalized image coordinates (x, y) = (X/Z, Y/Z) of a point in
/// the camera frame: returns the distorted normalized coordinates (OpenCV model).
Vec2 distort_normalized(const CameraIntrinsics& k, const Vec2& xn) noexcept;

/// Pixel (u, v) of undistorted normalized coordinates: distortion, then
/// u = f x_d + cx, v = f y_d + cy.
Vec2 normalized_to_pixel(const CameraIntrinsics& k, const Vec2& xn) noexcept;

/// Inverse of normalized_to_pixel: undistorted normalized coordinates of a
/// measured pixel, by Newton's method on the 2 x 2 distortion map (converges to
/// rounding inside monotone_radius_sq). Exact inverse of the affine map when
/// there is no distortion.
Vec2 pixel_to_normalized(const CameraIntrinsics& k, const Vec2& px) noexcept;

/// Largest undistorted r^2 = x^2 + y^2 up to which the radial distortion map
/// r -> r (1 + k1 r^2 + k2 r^4) is increasing (the first zero of
/// 1 + 3 k1 r^2 + 5 k2 r^4); +inf when it increases everywhere. Beyond it the
/// model folds back and would put points from behind the field of view into the
/// image, so the rig treats such points as not imaged. Tangential terms are
/// ignored here: they are small for real lenses.
double monotone_radius_sq(const CameraIntrinsics& k) noexcept;

/// True when 0 <= u < width and 0 <= v < height.
inline bool in_image(const CameraIntrinsics& k, const Vec2& px) noexcept {
  return px.x() >= 0.0 && px.x() < k.width && px.y() >= 0.0 && px.y() < k.height;
}

}  // namespace auvplan::vision
