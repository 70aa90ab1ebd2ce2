#include "auvplan/perception/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/core/validate.hpp"
#include "auvplan/vision/parallax.hpp"

namespace auvplan::perception {

namespace {

constexpr double kDeg = 57.29577951308232;

/// Distance from p to the shape's surface, negative inside.
double distance_to(const ObstacleShape& s, const Vec3& p) {
  if (s.kind == ShapeKind::sphere) return (p - s.center).norm() - s.radius;
  const double radial = std::hypot(p.x() - s.center.x(), p.y() - s.center.y()) - s.radius;
  const double above = p.z() - (s.center.z() + s.height);
  const double below = s.center.z() - p.z();
  const double vertical = std::max(above, below);
  if (radial <= 0.0 && vertical <= 0.0) return std::max(radial, vertical);
  return std::hypot(std::max(radial, 0.0), std::max(vertical, 0.0));
}

/// Whether the convex shape's surface at its point p faces `eye`: a column's lid from above,
/// its wall from outside the tangent plane (a rim point is on both), a sphere likewise.
bool faces(const ObstacleShape& s, const Vec3& p, const Vec3& eye) {
  if (s.kind == ShapeKind::sphere) return (p - s.center).dot(eye - p) > 0.0;
  constexpr double kOnFace = 1e-6;  // m, the surface grid's rounding
  const double top = s.center.z() + s.height;
  const Eigen::Vector2d radial = (p - s.center).head<2>();
  const bool lid = p.z() >= top - kOnFace && eye.z() > top;
  const bool wall = radial.norm() >= s.radius - kOnFace && radial.dot((eye - p).head<2>()) > 0.0;
  return lid || wall;
}

/// Whether `labels` has `id` within a pixel of the continuous pixel position px.
bool labelled_near(const LabelImage& labels, const Vec2& px, int id) {
  const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u >= 0 && v >= 0 && u < labels.width && v < labels.height && labels.at(u, v) == id)
        return true;
    }
  return false;
}

/// |a - b| in degrees onto `errors`, unless both are 0: outside Corollary 2's window both
/// values are 0 and the error is exact, which would pull the median to 0.
void add_inside_window(std::vector<double>& errors, double a, double b) {
  if (a != 0.0 || b != 0.0) errors.push_back(std::abs(a - b) * kDeg);
}

void require_same_size(const LabelImage& truth, const LabelImage& blobs, const char* who) {
  if (truth.width != blobs.width || truth.height != blobs.height || !truth.well_formed() ||
      !blobs.well_formed())
    throw ConfigError(std::string(who) + ": the truth and blob label images differ in size");
}

/// Where a pixel showing an obstacle went.
enum PixelFate : std::size_t { own_blob, other_blob, false_blob, no_blob, kFates };

MissCause miss_cause(const std::array<int, kFates>& fate, int area, std::size_t picture_px) {
  if (fate[other_blob] >= fate[false_blob] && fate[other_blob] >= fate[no_blob])
    return MissCause::merged;
  if (fate[false_blob] >= fate[no_blob]) return MissCause::in_false_blob;
  return 2 * static_cast<std::size_t>(area) >= picture_px ? MissCause::fills_picture
                                                          : MissCause::unsegmented;
}

}  // namespace

Issues validate(const AccuracyParams& p) {
  Issues issues;
  const IssueSink sink(issues);
  sink.include("detector", validate(p.detector));
  sink.include("match", validate(p.match));
  sink.include("shape_fit", validate(p.shape_fit));
  sink.in_range("min_visible_px", p.min_visible_px, 1.0, 1e8);
  return issues;
}

std::vector<int> solids_of(const std::vector<world::Obstacle>& obstacles) {
  const std::size_t n = obstacles.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // Swept along x: only obstacles whose x extents overlap are tested, so a large scene spread
  // along x costs about n log n, not n^2.
  const auto x_extent = [&](std::size_t i) {
    const ObstacleShape& s = obstacles[i].shape;
    return std::pair{s.center.x() - s.radius, s.center.x() + s.radius};
  };
  std::vector<std::size_t> by_x(n);
  for (std::size_t i = 0; i < n; ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return x_extent(a).first < x_extent(b).first; });
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t q = k + 1; q < n && x_extent(by_x[q]).first < x_extent(by_x[k]).second; ++q)
      if (overlaps(obstacles[by_x[k]].shape, obstacles[by_x[q]].shape))
        parent[root(by_x[k])] = root(by_x[q]);
  std::vector<int> solid(n), number(n, -1);
  int solids = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int& id = number[root(i)];
    if (id < 0) id = solids++;
    solid[i] = id;
  }
  return solid;
}

LabelImage solid_labels(const LabelImage& truth, const std::vector<int>& solid_of) {
  LabelImage out = truth;
  for (std::uint16_t& v : out.ids) {
    if (v == 0) continue;
    if (v > solid_of.size())
      throw ConfigError("solid_labels: label " + std::to_string(v) + " beyond the " +
                        std::to_string(solid_of.size()) + " obstacles");
    v = static_cast<std::uint16_t>(solid_of[v - 1u] + 1);
  }
  return out;
}

std::vector<int> blob_sources(const LabelImage& truth, const LabelImage& blobs, int detections) {
  require_same_size(truth, blobs, "blob_sources");
  int labels = 0;
  for (std::uint16_t v : truth.ids) labels = std::max(labels, static_cast<int>(v));
  // counts(k, l): pixels of blob k showing label l (0 = no obstacle).
  std::vector<int> counts(static_cast<std::size_t>(detections) * (labels + 1), 0);
  for (std::size_t i = 0; i < blobs.ids.size(); ++i) {
    const int k = blobs.ids[i];
    if (k == 0 || k > detections) continue;
    ++counts[static_cast<std::size_t>(k - 1) * (labels + 1) + truth.ids[i]];
  }
  std::vector<int> sources(static_cast<std::size_t>(detections), -1);
  for (int k = 0; k < detections; ++k) {
    const auto row = counts.begin() + static_cast<std::ptrdiff_t>(k) * (labels + 1);
    const auto best = std::max_element(row, row + labels + 1);
    sources[static_cast<std::size_t>(k)] = static_cast<int>(best - row) - 1;
  }
  return sources;
}

std::vector<bool> whole_obstacles(const LabelImage& truth, int obstacles) {
  if (!truth.well_formed())
    throw ConfigError("whole_obstacles: the label image's size does not match its buffer");
  std::vector<bool> whole(static_cast<std::size_t>(obstacles), true);
  std::vector<bool> shown(static_cast<std::size_t>(obstacles), false);
  const int w = truth.width, h = truth.height;
  const auto cut = [&](int id) {
    if (id >= 1 && id <= obstacles) whole[static_cast<std::size_t>(id - 1)] = false;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int id = truth.at(x, y);
      if (id == 0) continue;
      if (id <= obstacles) shown[static_cast<std::size_t>(id - 1)] = true;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) cut(id);
      // Each touching pair once: the right and the lower neighbour.
      for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
        if (nx >= w || ny >= h) continue;
        const int other = truth.at(nx, ny);
        if (other != 0 && other != id) cut(id), cut(other);
      }
    }
  for (std::size_t j = 0; j < whole.size(); ++j) whole[j] = whole[j] && shown[j];
  return whole;
}

Eigen::Matrix3Xd points_shown_in_both(const vision::StereoRig& rig, vision::StereoPair pair,
                                      const Vec4& eta, const ObstacleShape& shape,
                                      const Eigen::Matrix3Xd& surface, int obstacle,
                                      const LabelImage& first, const LabelImage& second) {
  const vision::CameraIntrinsics& k = rig.intrinsics();
  for (const LabelImage* l : {&first, &second})
    if (!l->well_formed() || l->width != k.width || l->height != k.height)
      throw ConfigError("points_shown_in_both: a label image is " + std::to_string(l->width) +
                        " x " + std::to_string(l->height) + "; expected the rig's " +
                        std::to_string(k.width) + " x " + std::to_string(k.height));
  const bool h = pair == vision::StereoPair::horizontal;
  const std::array<vision::Camera, 2> cams = {h ? vision::Camera::a : vision::Camera::c,
                                              h ? vision::Camera::b : vision::Camera::d};
  const std::array<const LabelImage*, 2> labels = {&first, &second};
  std::vector<bool> shown(static_cast<std::size_t>(surface.cols()), true);
  Eigen::Matrix3Xd px(3, surface.cols());
  for (std::size_t c = 0; c < 2; ++c) {
    const vision::CameraPose pose = rig.camera_pose(eta, cams[c]);
    const Vec3 eye = -pose.rotation.transpose() * pose.translation;
    rig.project(eta, cams[c], surface, px);
    for (Eigen::Index i = 0; i < surface.cols(); ++i) {
      const Vec2 at = px.col(i).head<2>();
      const auto j = static_cast<std::size_t>(i);
      shown[j] = shown[j] && at.allFinite() && vision::in_image(k, at) &&
                 faces(shape, surface.col(i), eye) && labelled_near(*labels[c], at, obstacle + 1);
    }
  }
  Eigen::Matrix3Xd out(3, std::count(shown.begin(), shown.end(), true));
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < surface.cols(); ++i)
    if (shown[static_cast<std::size_t>(i)]) out.col(n++) = surface.col(i);
  return out;
}

PictureScore score_picture(const LabelImage& truth, const LabelImage& blobs,
                           const std::vector<int>& sources, int obstacles, int min_visible_px) {
  require_same_size(truth, blobs, "score_picture");
  // fates[j]: where the pixels of label j (0 = no obstacle) went.
  std::vector<std::array<int, kFates>> fates(static_cast<std::size_t>(obstacles) + 1);
  for (std::size_t i = 0; i < truth.ids.size(); ++i) {
    const int j = truth.ids[i];
    if (j > obstacles) continue;
    const int k = blobs.ids[i];
    const int src = k > 0 && k <= static_cast<int>(sources.size())
                        ? sources[static_cast<std::size_t>(k) - 1]
                        : -2;
    const PixelFate f = src == -2      ? no_blob
                        : src == -1    ? false_blob
                        : src == j - 1 ? own_blob
                                       : other_blob;
    ++fates[static_cast<std::size_t>(j)][f];
  }
  PictureScore s;
  std::vector<int> blobs_of(static_cast<std::size_t>(obstacles), 0);
  for (int src : sources) {
    if (src < 0)
      ++s.false_blobs;
    else if (src < obstacles)
      ++blobs_of[static_cast<std::size_t>(src)];
  }
  // A blob that mostly shows obstacle j holds some of its pixels, so j is found exactly when
  // some of its pixels are in such a blob.
  for (int j = 0; j < obstacles; ++j) {
    const std::array<int, kFates>& fate = fates[static_cast<std::size_t>(j) + 1];
    int area = 0;
    for (int n : fate) area += n;
    if (area < min_visible_px) continue;
    ++s.visible;
    if (blobs_of[static_cast<std::size_t>(j)] >= 2) ++s.split;
    if (fate[own_blob] > 0)
      ++s.found;
    else
      ++s.missed[static_cast<std::size_t>(miss_cause(fate, area, truth.ids.size()))];
  }
  return s;
}

PoseAccuracy measure_pose(const Renderer& renderer, const world::ScenarioParams& scene,
                          const std::vector<Eigen::Matrix3Xd>& surfaces, const Vec4& eta,
                          std::uint64_t seed, const AccuracyParams& p) {
  if (Issues issues = validate(p); !issues.empty())
    throw ConfigError("perception: " + format_issues(issues));
  if (surfaces.size() != scene.obstacles.size())
    throw ConfigError("measure_pose: " + std::to_string(surfaces.size()) +
                      " surface point sets for " + std::to_string(scene.obstacles.size()) +
                      " obstacles; expected one per obstacle");
  const vision::StereoRig& rig = renderer.rig();
  const auto views = render_rig(renderer, scene, eta, seed);
  const int obstacles = static_cast<int>(scene.obstacles.size());
  const std::vector<int> solid_of = solids_of(scene.obstacles);
  const int solids = solid_of.empty() ? 0 : *std::max_element(solid_of.begin(), solid_of.end()) + 1;
  // The pairs' measurements, as measure_pair makes them (A, B then C, D).
  std::array<PairMeasurement, 2> pairs;
  const auto detections = [&](std::size_t c) -> std::vector<Detection>& {
    return c % 2 == 0 ? pairs[c / 2].first : pairs[c / 2].second;
  };
  const auto blobs_of = [&](std::size_t c) -> LabelImage& {
    return c % 2 == 0 ? pairs[c / 2].first_blobs : pairs[c / 2].second_blobs;
  };
  std::array<std::vector<int>, 4> sources;
  std::array<std::vector<bool>, 4> whole;
  PoseAccuracy out;
  for (std::size_t c = 0; c < 4; ++c) {
    LabelImage& blobs = blobs_of(c);
    detections(c) =
        p.segmentation == Segmentation::labels
            ? detections_of_labels(views[c].image, views[c].labels, p.detector.min_area_px, &blobs)
            : detect_obstacles(views[c].image, p.detector, &blobs);
    const int found = static_cast<int>(detections(c).size());
    sources[c] = blob_sources(views[c].labels, blobs, found);
    out.shape_pictures[c] =
        score_picture(views[c].labels, blobs, sources[c], obstacles, p.min_visible_px);
    const LabelImage bodies = solid_labels(views[c].labels, solid_of);
    out.pictures[c] =
        score_picture(bodies, blobs, blob_sources(bodies, blobs, found), solids, p.min_visible_px);
    whole[c] = whole_obstacles(views[c].labels, obstacles);
  }
  const vision::StereoPair pair_of[] = {vision::StereoPair::horizontal,
                                        vision::StereoPair::vertical};
  for (std::size_t k = 0; k < 2; ++k)
    pairs[k].matches = match_pair(rig, pair_of[k], pairs[k].first, pairs[k].second, p.match);
  if (p.model == ParallaxModel::shapes) fit_shapes(rig, pairs[0], pairs[1], p.shape_fit);
  vision::ParallaxWorkspace ws;
  std::vector<vision::ObstacleParallax> geometric(scene.obstacles.size());
  for (std::size_t j = 0; j < surfaces.size(); ++j)
    vision::compute_parallax(rig, eta, surfaces[j], ws, geometric[j]);
  for (std::size_t k = 0; k < 2; ++k) {
    const vision::StereoPair pair = pair_of[k];
    const std::size_t a = 2 * k;
    const auto theta = [&](const vision::ObstacleParallax& g) {
      return k == 0 ? g.theta_h : g.theta_v;
    };
    std::vector<bool> measured(scene.obstacles.size(), false);
    const std::vector<MatchedObstacle>& matches = pairs[k].matches;
    std::vector<double> values;
    for (const MatchedObstacle& m : matches) {
      // The geometric cameras count surface points within Upsilon; so does the environment's
      // rendered source, by the match's nearest located point.
      const bool counted = !p.range_test || within_visible_distance(rig, m, p.model);
      const double detected = counted ? window_parallax(m, p.model) : 0.0;
      values.push_back(detected);
      const int j = sources[a][static_cast<std::size_t>(m.first)];
      if (j < 0 || j != sources[a + 1][static_cast<std::size_t>(m.second)]) {
        ++out.mismatched;
        continue;
      }
      const auto index = static_cast<std::size_t>(j);
      measured[index] = true;
      vision::ObstacleParallax shown;
      vision::compute_parallax(
          rig, eta,
          points_shown_in_both(rig, pair, eta, scene.obstacles[index].shape, surfaces[index], j,
                               views[a].labels, views[a + 1].labels),
          ws, shown);
      ParallaxSample sample{j,
                            pair,
                            theta(geometric[index]),
                            detected,
                            whole[a][index] && whole[a + 1][index],
                            theta(shown),
                            scene.obstacles[index].shape.kind};
      if (p.model == ParallaxModel::shapes && m.shape) sample.fitted = m.shape->kind;
      out.parallax.push_back(sample);
    }
    out.sum_detected[k] = sum_per_obstacle(
        same_obstacle_as(rig, pair, matches, pairs[k].first, pairs[k].second), values);
    for (std::size_t j = 0; j < geometric.size(); ++j) {
      out.sum_geometric[k] += theta(geometric[j]);
      if (theta(geometric[j]) > 0.0 && !measured[j]) ++out.unmatched[k];
    }
  }
  return out;
}

void DetectionCounts::add(const PictureScore& s) noexcept {
  visible += s.visible;
  found += s.found;
  for (std::size_t c = 0; c < kMissCauses; ++c) missed[c] += s.missed[c];
  split += s.split;
}

void DetectionCounts::add(const DetectionCounts& o) noexcept {
  visible += o.visible;
  found += o.found;
  for (std::size_t c = 0; c < kMissCauses; ++c) missed[c] += o.missed[c];
  split += o.split;
}

double DetectionCounts::rate() const noexcept {
  return visible > 0 ? static_cast<double>(found) / visible
                     : std::numeric_limits<double>::quiet_NaN();
}

double AccuracySummary::false_picture_rate() const noexcept {
  return pictures > 0 ? static_cast<double>(pictures_with_false) / pictures
                      : std::numeric_limits<double>::quiet_NaN();
}

void AccuracySummary::add(const PoseAccuracy& pose) {
  ++poses;
  for (const PictureScore& s : pose.pictures) {
    ++pictures;
    solids.add(s);
    false_blobs += s.false_blobs;
    if (s.false_blobs > 0) ++pictures_with_false;
  }
  for (const PictureScore& s : pose.shape_pictures) shapes.add(s);
  mismatched += pose.mismatched;
  // As for the window's samples: a pair with nothing in view on either side is exact.
  for (std::size_t k = 0; k < 2; ++k)
    if (pose.sum_detected[k] != 0.0 || pose.sum_geometric[k] != 0.0)
      (k == 0 ? sum_difference_h_deg : sum_difference_v_deg)
          .push_back((pose.sum_detected[k] - pose.sum_geometric[k]) * kDeg);
  unmatched_h += pose.unmatched[0];
  unmatched_v += pose.unmatched[1];
  for (const ParallaxSample& s : pose.parallax) {
    const bool h = s.pair == vision::StereoPair::horizontal;
    (h ? error_h_deg : error_v_deg).push_back(std::abs(s.detected - s.geometric) * kDeg);
    add_inside_window(h ? window_error_h_deg : window_error_v_deg, s.detected, s.geometric);
    if (s.whole)
      add_inside_window(h ? whole_window_error_h_deg : whole_window_error_v_deg, s.detected,
                        s.geometric);
    add_inside_window(h ? shown_window_error_h_deg : shown_window_error_v_deg, s.detected, s.shown);
    add_inside_window(h ? hidden_gap_h_deg : hidden_gap_v_deg, s.shown, s.geometric);
    if (s.detected == 0.0 && s.geometric == 0.0) continue;
    const std::size_t k = h ? 0 : 1;
    ++(!s.fitted ? unfitted : *s.fitted == s.kind ? fitted_right : fitted_wrong)[k];
  }
}

void AccuracySummary::add(const AccuracySummary& o) {
  poses += o.poses;
  pictures += o.pictures;
  solids.add(o.solids);
  shapes.add(o.shapes);
  pictures_with_false += o.pictures_with_false;
  false_blobs += o.false_blobs;
  mismatched += o.mismatched;
  for (std::size_t k = 0; k < 2; ++k) {
    fitted_right[k] += o.fitted_right[k];
    fitted_wrong[k] += o.fitted_wrong[k];
    unfitted[k] += o.unfitted[k];
  }
  for (std::vector<double> AccuracySummary::*v :
       {&AccuracySummary::error_h_deg, &AccuracySummary::error_v_deg,
        &AccuracySummary::window_error_h_deg, &AccuracySummary::window_error_v_deg,
        &AccuracySummary::whole_window_error_h_deg, &AccuracySummary::whole_window_error_v_deg,
        &AccuracySummary::shown_window_error_h_deg, &AccuracySummary::shown_window_error_v_deg,
        &AccuracySummary::hidden_gap_h_deg, &AccuracySummary::hidden_gap_v_deg,
        &AccuracySummary::sum_difference_h_deg, &AccuracySummary::sum_difference_v_deg})
    (this->*v).insert((this->*v).end(), (o.*v).begin(), (o.*v).end());
  unmatched_h += o.unmatched_h;
  unmatched_v += o.unmatched_v;
}

AccuracySummary measure_accuracy(const Renderer& renderer, const world::ScenarioParams& scene,
                                 const std::vector<Eigen::Matrix3Xd>& surfaces, int poses,
                                 std::uint64_t seed, const AccuracyParams& p) {
  if (poses < 1 || poses > kMaxAccuracyPoses)
    throw ConfigError("measure_accuracy: " + std::to_string(poses) + " poses; expected 1.." +
                      std::to_string(kMaxAccuracyPoses));
  Rng rng(seed);
  AccuracySummary summary;
  for (int i = 0; i < poses; ++i) {
    const Vec4 eta = random_free_pose(scene, 0.5, rng);
    summary.add(measure_pose(renderer, scene, surfaces, eta,
                             Rng::derived(seed, static_cast<std::uint64_t>(i) + 1).next_u64(), p));
  }
  return summary;
}

Vec4 random_free_pose(const world::ScenarioParams& scene, double margin, Rng& rng) {
  const Vec3& lo = scene.bounds.min;
  const Vec3& hi = scene.bounds.max;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const Vec3 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                 rng.uniform(lo.z(), hi.z()));
    const double psi = rng.uniform(-M_PI, M_PI);
    bool free = p.z() - scene.floor_z >= margin && scene.surface_z - p.z() >= margin;
    for (const world::Obstacle& o : scene.obstacles)
      free = free && distance_to(o.shape, p) >= margin;
    if (free) return Vec4(p.x(), p.y(), p.z(), psi);
  }
  throw Error("random_free_pose: no pose " + std::to_string(margin) +
              " m clear of every obstacle in 10^5 draws");
}

}  // namespace auvplan::perception
