#pragma once
// Pictures of the four cameras (paper Sec. II-A, Fig. 2; Sec. IV-B, Fig. 16) without a GPU:
// each pixel's ray is cast analytically against the scene's spheres, floor-standing columns,
// the floor and the surface, shaded (Lambert, light from the surface) and seen through water
// that absorbs and scatters (a per-channel Beer-Lambert path with backscatter), plus seeded
// sensor noise. A label image says which obstacle each pixel shows, the ground truth the
// detector (detect.hpp) is measured against and never reads.
//
// Why ray casting and not rasterised silhouettes: a ray per pixel is exact for every shape,
// through lens distortion (each pixel's undistorted ray is tabulated once), and with occlusion,
// and it is the reference the tests compare with the rig's analytic projections.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/image.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/core/types.hpp"
#include "auvplan/vision/stereo_rig.hpp"
#include "auvplan/world/scenario.hpp"

namespace auvplan::perception {

/// The water between the camera and what it sees, and the colours of the scene. Colours are
/// linear RGB in [0, 1]; an 8-bit pixel is 255 times the radiance. The defaults are clear
/// coastal water (red absorbed ten times faster than blue, Jerlov type I-II) over sand, with
/// orange obstacles as in the paper's pool (Fig. 16).
struct WaterParams {
  Vec3 attenuation = Vec3(0.40, 0.10, 0.06);       // 1/m, c per channel (R, G, B), in [0, 10]
  Vec3 backscatter = Vec3(0.04, 0.30, 0.40);       // -, colour of infinitely deep water, [0, 1]
  Vec3 obstacle_albedo = Vec3(0.95, 0.55, 0.20);   // -, obstacle surfaces, [0, 1]
  Vec3 floor_albedo = Vec3(0.60, 0.55, 0.45);      // -, the sea floor, [0, 1]
  Vec3 surface_radiance = Vec3(0.80, 0.95, 1.00);  // -, the surface seen from below, [0, 1]
  double ambient =
      0.35;  // -, share of the light that is diffuse (the rest from straight above), [0, 1]
  double noise_sigma = 2.0;  // grey levels, standard deviation of Gaussian sensor noise, [0, 64]
};

/// All problems of `w`, paths like "attenuation[0]" or "noise_sigma".
Issues validate(const WaterParams& w);

/// One camera's picture and its labels (LabelImage: 0 background, k + 1 obstacle k).
struct RenderedView {
  Image image;
  LabelImage labels;
};

/// Renders the rig's cameras. Builds each pixel's undistorted ray once (the four cameras share
/// their intrinsics); render() then allocates nothing when `out` already has the image size and
/// its thread has rendered a scene with as many obstacles. Each obstacle is ray-cast only on the
/// rows and pixels inside the bounds of its projection: a sphere wholly in front of the camera
/// takes the exact per-axis bounds of its own, anything else those of the part of its bounding
/// box in front of the camera (cut 1 cm out; what is nearer is in view only within 1.3 cm of
/// the default rig's camera, and a box that close is cast over the whole picture); then one pass
/// shades every pixel, obstacle, floor or surface, by one formula. All in float: relative to each
/// obstacle's centre it keeps micrometres, and float doubles the lanes of the vector units.
///
/// Sensor noise: a picture's noise is a run of standard normal deviates (in steps of 1/4096,
/// clipped at 8 sigma) from a table of 2^22 drawn once from a fixed seed, starting at an
/// offset drawn from the caller's Rng, times noise_sigma. Drawing a normal deviate per pixel
/// and channel cost 20 times the rest of the picture. Each picture's noise is white and
/// Gaussian; two pictures' noise fields are shifted runs of one sequence, which is nothing a
/// single-picture detector can see.
class Renderer {
 public:
  /// Validates `water`; throws ConfigError listing every issue.
  Renderer(const vision::StereoRig& rig, const WaterParams& water = {});

  /// The picture camera `cam` takes at pose eta = (x, y, z, psi) of `scene` (its obstacles,
  /// floor_z and surface_z). The noise's offset is the one draw from `rng`, so a seed gives
  /// one picture.
  /// Throws ConfigError when the scene has more than kMaxLabel obstacles.
  void render(const world::ScenarioParams& scene, const Vec4& eta, vision::Camera cam, Rng& rng,
              RenderedView& out) const;

  /// Advances `rng` as render() does, without a picture: a caller that renders cameras on
  /// several threads draws each picture's Rng state in the order one thread would.
  void skip(Rng& rng) const;

  /// The largest obstacle count a label image can name.
  static constexpr std::size_t kMaxLabel = 65535;
  /// The largest picture side the renderer takes, px (the constructor refuses larger).
  static constexpr int kMaxImageSide = 8192;

  const vision::StereoRig& rig() const noexcept { return rig_; }
  const WaterParams& water() const noexcept { return water_; }

 private:
  struct Scratch;
  // The nearest obstacle of each pixel, into the scratch's depth and the labels.
  void cast_obstacles(const world::ScenarioParams& scene, const vision::CameraPose& pose,
                      const Mat3& to_world, const Vec3& origin, Scratch& sc,
                      LabelImage& labels) const;
  // Every pixel's radiance: the obstacle, floor or surface it shows through the water; a
  // pixel whose obstacle hit lies beyond the floor or the surface loses its label.
  void shade(const world::ScenarioParams& scene, const Mat3& to_world, const Vec3& origin,
             Scratch& sc, LabelImage& labels) const;
  void write_pixels(Rng& rng, Scratch& sc, Image& image) const;
  // The picture's one draw: where its noise starts in the table (none without noise).
  std::size_t noise_offset(Rng& rng) const;

  vision::StereoRig rig_;
  WaterParams water_;
  // Undistorted normalised coordinates x and y of each pixel centre, row-major, planar (a
  // row's rays are contiguous for the batched ray casts); NaN where the lens model folds
  // (beyond monotone_radius_sq) and the pixel sees nothing defined.
  Eigen::ArrayXf cast_x_, cast_y_;
  // The same with 0 where folded, and |(x, y, 1)|, for the shading pass over every pixel.
  Eigen::ArrayXf ray_x_, ray_y_, ray_norm_;
  std::vector<Eigen::Index> folded_;
  // Per row, the range of the rays' y: rows outside an obstacle's bounds are skipped whole;
  // per column the range of their x, which bounds the pixels of a row worth a ray cast.
  std::vector<std::pair<double, double>> row_y_, col_x_;
  // m: how far from the camera the part of the view nearer than the renderer's near cut
  // reaches (the cut times |(x, y, 1)| at the widest x and tallest y of the rays), within which
  // an obstacle's box is cast over the whole picture.
  double near_reach_ = 0.0;
};

/// The four cameras' pictures at pose eta, in the order A, B, C, D, their noise drawn from one
/// Rng(seed) in that order. Throws ConfigError when eta is not finite or not inside the
/// scenario's bounds (a picture from outside the water the scenario describes means nothing).
std::array<RenderedView, 4> render_rig(const Renderer& renderer, const world::ScenarioParams& scene,
                                       const Vec4& eta, std::uint64_t seed);

}  // namespace auvplan::perception
