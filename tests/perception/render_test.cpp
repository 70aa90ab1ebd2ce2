#include "auvplan/perception/render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "perception/scenes.hpp"
#include "support/issues.hpp"

namespace auvplan::perception {
namespace {

using test::camera_world;
using test::clear_water;
using test::open_water;
using test::silhouette;
using vision::Camera;

const Vec4 kPose(0.0, 0.0, -2.0, 0.0);  // heading +x: camera z = world x

RenderedView render_one(const world::ScenarioParams& scene, const WaterParams& water,
                        Camera cam = Camera::a, const Vec4& eta = kPose, std::uint64_t seed = 1) {
  const vision::StereoRig rig;
  const Renderer renderer(rig, water);
  Rng rng(seed);
  RenderedView view;
  renderer.render(scene, eta, cam, rng, view);
  return view;
}

// A sphere on camera A's optical axis images as a disc of radius f tan(asin(rho / D)) about
// the principal point (a pinhole has no distortion by default).
TEST(RendererTest, SphereOnTheAxisIsADiscOfTheClosedFormRadius) {
  const vision::StereoRig rig;
  const double distance = 3.0, rho = 0.5;
  const Vec3 centre = camera_world(rig, kPose, Camera::a) + Vec3(distance, 0.0, 0.0);
  const RenderedView view =
      render_one(open_water({ObstacleShape::sphere(centre, rho)}), clear_water());
  const test::Silhouette s = silhouette(view.labels, 1);
  const double radius = rig.intrinsics().f_px * std::tan(std::asin(rho / distance));
  EXPECT_NEAR(s.centre.x(), rig.intrinsics().cx, 0.05);
  EXPECT_NEAR(s.centre.y(), rig.intrinsics().cy, 0.05);
  // Area within one pixel of radius: |area - pi r^2| <= 2 pi r.
  EXPECT_NEAR(s.area, std::numbers::pi * radius * radius, 2.0 * std::numbers::pi * radius);
  EXPECT_NEAR(0.5 * (s.u_max + 1 - s.u_min), radius, 1.0);
}

// Off the axis the silhouette is an ellipse whose extent along the offset is bounded by the
// two tangent rays at angles alpha -/+ beta from the axis, beta = asin(rho / D).
TEST(RendererTest, OffAxisSphereSpansTheTangentRays) {
  const vision::StereoRig rig;
  const double distance = 4.0, rho = 0.4, alpha = 0.35;  // rad, towards starboard (+u)
  const Vec3 cam = camera_world(rig, kPose, Camera::a);
  const Vec3 centre = cam + distance * Vec3(std::cos(alpha), -std::sin(alpha), 0.0);
  const RenderedView view =
      render_one(open_water({ObstacleShape::sphere(centre, rho)}), clear_water());
  const test::Silhouette s = silhouette(view.labels, 1);
  const double f = rig.intrinsics().f_px, cx = rig.intrinsics().cx,
               beta = std::asin(rho / distance);
  EXPECT_NEAR(s.u_min, cx + f * std::tan(alpha - beta), 1.0);
  EXPECT_NEAR(s.u_max + 1, cx + f * std::tan(alpha + beta), 1.0);
  EXPECT_NEAR(s.centre.y(), rig.intrinsics().cy, 0.05);  // level with the camera
  // The centre's own projection is inside the silhouette.
  Eigen::Matrix3Xd out(3, 1);
  rig.project(kPose, Camera::a, centre, out);
  EXPECT_EQ(view.labels.at(static_cast<int>(out(0, 0)), static_cast<int>(out(1, 0))), 1);
}

// Through a barrel lens (k1 < 0) the tangent rays land where the lens model puts them: the
// renderer's per-pixel rays are the inverse of vision::normalized_to_pixel.
TEST(RendererTest, DistortedLensPutsTheSilhouetteWhereTheLensModelProjects) {
  vision::StereoRigParams p;
  p.intrinsics.k1 = -0.2;
  p.intrinsics.k2 = 0.03;
  const vision::StereoRig rig(p);
  const Renderer renderer(rig, clear_water());
  const double distance = 4.0, rho = 0.4, alpha = 0.4;
  const Vec3 cam = camera_world(rig, kPose, Camera::a);
  const Vec3 centre = cam + distance * Vec3(std::cos(alpha), -std::sin(alpha), 0.0);
  Rng rng(1);
  RenderedView view;
  renderer.render(open_water({ObstacleShape::sphere(centre, rho)}), kPose, Camera::a, rng, view);
  const test::Silhouette s = silhouette(view.labels, 1);
  const double beta = std::asin(rho / distance);
  const auto u_of = [&](double angle) {
    return vision::normalized_to_pixel(rig.intrinsics(), Vec2(std::tan(angle), 0.0)).x();
  };
  EXPECT_NEAR(s.u_min, u_of(alpha - beta), 1.0);
  EXPECT_NEAR(s.u_max + 1, u_of(alpha + beta), 1.0);
  // Barrel distortion pulls the far edge in by more than a pixel: the test can tell the lenses
  // apart.
  EXPECT_GT(
      rig.intrinsics().cx + rig.intrinsics().f_px * std::tan(alpha + beta) - u_of(alpha + beta),
      5.0);
}

// A column standing on the floor straight ahead: its edges are the tangent rays in the
// horizontal plane, and its top edge is the near rim of the top disc.
TEST(RendererTest, ColumnEdgesAndTopMatchTheGeometry) {
  const vision::StereoRig rig;
  const double distance = 3.0, rho = 0.3, height = 3.0;  // top at z = -1, above the camera
  const Vec3 cam = camera_world(rig, kPose, Camera::a);
  const Vec3 base(cam.x() + distance, cam.y(), -4.0);
  const RenderedView view =
      render_one(open_water({ObstacleShape::column(base, rho, height)}), clear_water());
  const test::Silhouette s = silhouette(view.labels, 1);
  const double f = rig.intrinsics().f_px, cx = rig.intrinsics().cx, cy = rig.intrinsics().cy;
  const double half = std::asin(rho / distance);
  EXPECT_NEAR(s.u_min, cx - f * std::tan(half), 1.0);
  EXPECT_NEAR(s.u_max + 1, cx + f * std::tan(half), 1.0);
  // The top rim nearest the camera, (distance - rho) ahead and (top - z) above it.
  EXPECT_NEAR(s.v_min, cy - f * (-1.0 - cam.z()) / (distance - rho), 1.0);
  EXPECT_EQ(s.v_max,
            rig.intrinsics().height - 1);  // down to the bottom row: it stands on the floor
}

TEST(RendererTest, NearerObstacleHidesTheFartherOne) {
  const vision::StereoRig rig;
  const Vec3 cam = camera_world(rig, kPose, Camera::a);
  const RenderedView view =
      render_one(open_water({ObstacleShape::sphere(cam + Vec3(5, 0, 0), 1.0),
                             ObstacleShape::sphere(cam + Vec3(2, 0, 0), 0.3)}),
                 clear_water());
  EXPECT_EQ(view.labels.at(320, 240), 2);
  EXPECT_GT(silhouette(view.labels, 1).area, 0);  // the far one still shows around the near one
}

// The nearest obstacle along one ray o + s d (s > 0) in double precision, written apart from
// the renderer's float casts: 0 for none.
std::uint16_t nearest_obstacle(const world::ScenarioParams& scene, const Vec3& o, const Vec3& d) {
  double best = std::numeric_limits<double>::infinity();
  std::uint16_t id = 0;
  const auto take = [&](double s, std::size_t j) {
    if (s > 0.0 && s < best) best = s, id = static_cast<std::uint16_t>(j + 1);
  };
  for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
    const ObstacleShape& sh = scene.obstacles[j].shape;
    const bool sphere = sh.kind == ShapeKind::sphere;
    Vec3 oc = o - sh.center, dd = d;
    if (!sphere) oc.z() = dd.z() = 0.0;  // the wall: a circle in the horizontal plane
    const double a = dd.squaredNorm(), b = oc.dot(dd), c = oc.squaredNorm() - sh.radius * sh.radius;
    if (const double disc = b * b - a * c; a > 0.0 && disc >= 0.0)
      for (const double s : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a}) {
        const double z = o.z() + s * d.z();
        if (sphere || (z >= sh.center.z() && z <= sh.center.z() + sh.height)) take(s, j);
      }
    if (!sphere && d.z() != 0.0) {  // the top disc
      const double s = (sh.center.z() + sh.height - o.z()) / d.z();
      if ((o + s * d - sh.center).head<2>().norm() <= sh.radius) take(s, j);
    }
  }
  return id;
}

// Pixels whose label differs from the exact cast's, and those of them that no 4-neighbour
// tells apart from the exact cast's own label (not on a silhouette's edge).
std::pair<int, int> label_differences(const LabelImage& got, const LabelImage& exact) {
  int differ = 0, off_edge = 0;
  for (int v = 0; v < exact.height; ++v)
    for (int u = 0; u < exact.width; ++u) {
      if (got.at(u, v) == exact.at(u, v)) continue;
      ++differ;
      bool edge = false;
      for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nu = u + du, nv = v + dv;
        edge |= nu >= 0 && nu < exact.width && nv >= 0 && nv < exact.height &&
                exact.at(nu, nv) != exact.at(u, v);
      }
      off_edge += !edge;
    }
  return {differ, off_edge};
}

// Obstacles close round the camera, many reaching behind its plane (a random column and
// sphere within 1.2 m of it, 300 placements less those with the camera inside one, through a
// pinhole and a barrel lens): the
// renderer casts each obstacle only within bounds from the part of its bounding box in front
// of the camera, so every pixel must still show what a ray cast over the whole picture shows.
// Float and double may part only on a silhouette's edge.
TEST(RendererTest, ObstaclesCloseRoundTheCameraShowWhereAWholePictureCastDoes) {
  Rng rng(5);
  long differ = 0, straddling = 0, shown = 0, pictures = 0;
  for (const double k1 : {0.0, -0.2}) {
    vision::StereoRigParams p;
    p.intrinsics.width = 160;
    p.intrinsics.height = 120;
    p.intrinsics.f_px = 126.25;
    p.intrinsics.cx = 80.0;
    p.intrinsics.cy = 60.0;
    p.intrinsics.k1 = k1;
    const vision::StereoRig rig(p);
    const Renderer renderer(rig, clear_water());
    const vision::CameraPose pose = rig.camera_pose(kPose, Camera::a);
    const Mat3 to_world = pose.rotation.transpose();
    const Vec3 cam = camera_world(rig, kPose, Camera::a);
    const auto check = [&](const world::ScenarioParams& scene, const std::string& what) {
      RenderedView view;
      Rng noise(1);
      renderer.render(scene, kPose, Camera::a, noise, view);
      LabelImage exact = view.labels;
      const vision::CameraIntrinsics& k = rig.intrinsics();
      long seen = 0;
      for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u) {
          const Vec2 xn = vision::pixel_to_normalized(k, Vec2(u + 0.5, v + 0.5));
          const bool folded = xn.squaredNorm() > rig.monotone_radius_sq();
          const std::uint16_t id =
              folded ? 0 : nearest_obstacle(scene, cam, to_world * Vec3(xn.x(), xn.y(), 1.0));
          exact.ids[static_cast<std::size_t>(v * k.width + u)] = id;
          seen += id != 0;
        }
      const auto [d, off_edge] = label_differences(view.labels, exact);
      EXPECT_EQ(off_edge, 0) << "k1 " << k1 << ", " << what << ": " << d << " differ";
      differ += d;
      shown += seen;
      ++pictures;
      return seen;
    };
    for (int trial = 0; trial < 150; ++trial) {
      const auto near_cam = [&] {
        return Vec3(cam + Vec3(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), 0.0));
      };
      const Vec3 base = near_cam(), centre = near_cam() + Vec3(0, 0, rng.uniform(-1.0, 1.0));
      const double rc = rng.uniform(0.05, 0.8), rs = rng.uniform(0.05, 0.8),
                   height = rng.uniform(0.5, 3.8);
      if ((cam - base).head<2>().norm() <= rc || (cam - centre).norm() <= rs) continue;
      straddling += std::abs((pose.rotation * centre + pose.translation).z()) < rs;
      check(open_water({ObstacleShape::column(Vec3(base.x(), base.y(), -4.0), rc, height),
                        ObstacleShape::sphere(centre, rs)}),
            "trial " + std::to_string(trial));
    }
    // A bead 9 mm across beside the lens, across the camera's plane and nearer than any cut
    // a few mm out could keep: it fills a side of the picture.
    const long bead = check(
        open_water({ObstacleShape::sphere(cam + Vec3(0.001, -0.005, 0), 0.0045)}), "the bead");
    EXPECT_GT(bead, 19200 / 5) << "k1 " << k1;
  }
  EXPECT_GT(straddling, 40);                // spheres across the camera's plane
  EXPECT_GT(shown, pictures * 19200 / 10);  // and the obstacles fill much of the pictures
  EXPECT_LT(differ, shown / 10000);
}

TEST(RendererTest, ClearWaterShowsEachAlbedoExactly) {
  const vision::StereoRig rig;
  const WaterParams w = clear_water();
  const Vec3 cam = camera_world(rig, kPose, Camera::a);
  const RenderedView view =
      render_one(open_water({ObstacleShape::sphere(cam + Vec3(3, 0, 0), 0.5)}), w);
  const auto rgb = [&](int u, int v) {
    const Color c = view.image.at(u, v);
    return Vec3(c.r, c.g, c.b);
  };
  EXPECT_TRUE(rgb(320, 240).isApprox((255.0 * w.obstacle_albedo).array().round().matrix()));
  EXPECT_TRUE(rgb(320, 470).isApprox((255.0 * w.floor_albedo).array().round().matrix()));
  EXPECT_TRUE(rgb(320, 5).isApprox((255.0 * w.surface_radiance).array().round().matrix()));
  EXPECT_EQ(view.labels.at(320, 470), 0);
}

// Beer-Lambert with backscatter, checked on the floor pixel straight below the horizon of
// column u = cx: L = rho E(z_floor) e^(-c s) + B (1 - e^(-c s)), s the ray's path length.
TEST(RendererTest, FloorPixelFollowsBeerLambertWithBackscatter) {
  const vision::StereoRig rig;
  WaterParams w;
  w.noise_sigma = 0.0;
  w.ambient = 0.5;
  const RenderedView view = render_one(open_water({}), w);
  const int u = 320, v = 400;
  const Vec2 xn = vision::pixel_to_normalized(rig.intrinsics(), Vec2(u + 0.5, v + 0.5));
  const Vec3 ray(1.0, -xn.x(), -xn.y());  // body axes: cam (x, y, z) = (-y_b, -z_b, x_b)
  const double depth_below = -4.0 - kPose(2);
  const double s = depth_below / ray.z() * ray.norm();
  const Color c = view.image.at(u, v);
  const Vec3 got(c.r, c.g, c.b);
  for (int ch = 0; ch < 3; ++ch) {
    const double through = std::exp(-w.attenuation(ch) * s);
    const double lit = w.floor_albedo(ch) * std::exp(-w.attenuation(ch) * 4.0);  // surface to floor
    EXPECT_NEAR(got(ch), 255.0 * (lit * through + w.backscatter(ch) * (1.0 - through)), 0.5) << ch;
  }
}

TEST(RendererTest, NoiseIsSeededAndHasItsStandardDeviation) {
  WaterParams w = clear_water();
  w.noise_sigma = 4.0;
  const world::ScenarioParams scene = open_water({});
  const RenderedView a = render_one(scene, w, Camera::a, kPose, 7);
  const RenderedView b = render_one(scene, w, Camera::a, kPose, 7);
  const RenderedView c = render_one(scene, w, Camera::a, kPose, 8);
  EXPECT_EQ(a.image.bgr, b.image.bgr);
  EXPECT_NE(a.image.bgr, c.image.bgr);
  // The floor rows are a flat 255 * albedo without noise: the residual's spread is sigma.
  double sum = 0, sum_sq = 0;
  int n = 0;
  const RenderedView clean = render_one(scene, clear_water());
  for (int v = 300; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const double d = a.image.at(u, v).g - clean.image.at(u, v).g;
      sum += d, sum_sq += d * d, ++n;
    }
  const double sd = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 4.0, 0.1);
}

// skip() advances an Rng as a picture does: B rendered after skipping A is B rendered after
// A, with noise; without noise neither draws.
TEST(RendererTest, SkipAdvancesTheRngAsAPictureDoes) {
  const vision::StereoRig rig;
  const world::ScenarioParams scene = open_water({});
  for (const double sigma : {3.0, 0.0}) {
    WaterParams w = clear_water();
    w.noise_sigma = sigma;
    const Renderer renderer(rig, w);
    Rng in_order(5), skipped(5);
    RenderedView a, b_in_order, b_skipped;
    renderer.render(scene, kPose, Camera::a, in_order, a);
    renderer.render(scene, kPose, Camera::b, in_order, b_in_order);
    renderer.skip(skipped);
    renderer.render(scene, kPose, Camera::b, skipped, b_skipped);
    EXPECT_EQ(b_in_order.image.bgr, b_skipped.image.bgr) << sigma;
    EXPECT_EQ(in_order.next_u64(), skipped.next_u64()) << sigma;
    Rng untouched(5), after(5);
    renderer.skip(after);
    EXPECT_EQ(sigma > 0.0, untouched.next_u64() != after.next_u64()) << sigma;
  }
}

TEST(RendererTest, EachCameraSeesFromItsOwnPlace) {
  // A sphere 3 m ahead of the rig centre is right of centre in A (the left camera), left of
  // centre in B, below centre in C (upper) and above in D, by f B / 2 / D.
  const vision::StereoRig rig;
  const Vec3 centre(0.23 + 3.0, 0.0, -2.0);
  const world::ScenarioParams scene = open_water({ObstacleShape::sphere(centre, 0.2)});
  const double f = rig.intrinsics().f_px;
  const double dh = f * 0.5 * rig.params().baseline_h / 3.0,
               dv = f * 0.5 * rig.params().baseline_v / 3.0;
  EXPECT_NEAR(silhouette(render_one(scene, clear_water(), Camera::a).labels, 1).centre.x(),
              320 + dh, 0.2);
  EXPECT_NEAR(silhouette(render_one(scene, clear_water(), Camera::b).labels, 1).centre.x(),
              320 - dh, 0.2);
  EXPECT_NEAR(silhouette(render_one(scene, clear_water(), Camera::c).labels, 1).centre.y(),
              240 + dv, 0.2);
  EXPECT_NEAR(silhouette(render_one(scene, clear_water(), Camera::d).labels, 1).centre.y(),
              240 - dv, 0.2);
}

// A camera file or config can name any size; the renderer holds a few arrays of that many
// pixels, so it refuses sides above kMaxImageSide before allocating.
TEST(RendererTest, OversizedPicturesAreRefusedBeforeAllocating) {
  vision::StereoRigParams p;
  p.intrinsics.width = Renderer::kMaxImageSide + 1;
  p.intrinsics.cx = 0.5 * p.intrinsics.width;
  try {
    const Renderer r{vision::StereoRig(p)};
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 8192 px"), std::string::npos) << e.what();
  }
}

// With the noise on, a horizontal ray (the horizon row of a level camera) and rays that meet
// the floor or the surface stay finite: the picture has no pixel that came from a NaN.
TEST(RendererTest, EveryPixelOfAPictureWithNoiseIsFromItsScene) {
  WaterParams w;
  w.attenuation.setZero();  // no attenuation: an endless horizontal ray must not give NaN
  const RenderedView view = render_one(open_water({}), w);
  int black = 0;
  for (std::size_t i = 0; i < view.image.bgr.size(); ++i) black += view.image.bgr[i] == 0;
  EXPECT_LT(black, 50);  // a black pixel would be a NaN clamped; noise gives a few zeros at most
}

TEST(RendererTest, InvalidWaterIsRefusedWithEveryKey) {
  WaterParams w;
  w.attenuation(1) = -0.1;
  w.noise_sigma = 100.0;
  w.ambient = std::nan("");
  try {
    const Renderer r(vision::StereoRig(), w);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("attenuation[1]"), std::string::npos) << m;
    EXPECT_NE(m.find("noise_sigma"), std::string::npos) << m;
    EXPECT_NE(m.find("ambient"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace auvplan::perception
