// Benchmarks of the vision module: parallax of the paper scenario's obstacles
// (Sec. IV-A, Fig. 9) and the sonar. Run:
//   build-vision/bench/bench_vision --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "auvplan/vision/parallax.hpp"
#include "auvplan/vision/sonar.hpp"
#include "vision/surface_points.hpp"

namespace {

using auvplan::ObstacleShape;
using auvplan::Vec3;
using auvplan::Vec4;
namespace vision = auvplan::vision;

// Paper scenario: spheres S1, S2 and columns C1-C5 standing on the floor z = -4.
std::vector<ObstacleShape> paper_obstacles() {
  std::vector<ObstacleShape> o;
  o.push_back(ObstacleShape::sphere(Vec3(3, 7, -1.3), 1.0));
  o.push_back(ObstacleShape::sphere(Vec3(8, 3, -0.3), 1.2));
  const double columns[5][4] = {
      {1, 3, 1, 2}, {3, 0.5, 0.7, 2.7}, {5, 5, 1, 1.7}, {8, 3, 1.2, 1.5}, {8.5, 6, 1, 2.5}};
  for (const auto& c : columns)
    o.push_back(ObstacleShape::column(Vec3(c[0], c[1], -4.0), c[2], c[3]));
  return o;
}

const Vec4 kPose(4.0, 4.0, -2.0, 0.7);

void BM_ParallaxPaperScenario(benchmark::State& state) {
  const vision::StereoRig rig;
  std::vector<Eigen::Matrix3Xd> points;
  Eigen::Index total = 0;
  for (const ObstacleShape& s : paper_obstacles()) {
    points.push_back(auvplan::test::surface_points(s));
    total += points.back().cols();
  }
  vision::ParallaxWorkspace ws;
  std::vector<vision::ObstacleParallax> out(points.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < points.size(); ++i)
      vision::compute_parallax(rig, kPose, points[i], ws, out[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(total);
  state.counters["visible_h"] = 0;
  int vis = 0;
  for (const auto& o : out) vis += o.count_h;
  state.counters["visible_h"] = vis;
  state.counters["sum_rad"] = vision::parallax_sum(out);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(total) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParallaxPaperScenario);

// N random points in a box ahead of the vehicle, all in one matrix.
Eigen::Matrix3Xd random_points(Eigen::Index n) {
  auvplan::Rng rng(7);
  Eigen::Matrix3Xd p(3, n);
  for (Eigen::Index j = 0; j < n; ++j)
    p.col(j) = Vec3(rng.uniform(0.3, 6.0), rng.uniform(-3, 3), rng.uniform(-2, 2));
  return p;
}

void BM_ParallaxRandomPoints(benchmark::State& state) {
  const vision::StereoRig rig;
  const Eigen::Matrix3Xd p = random_points(state.range(0));
  vision::ParallaxWorkspace ws;
  vision::ObstacleParallax out;
  for (auto _ : state) {
    vision::compute_parallax(rig, Vec4(0, 0, 0, 0), p, ws, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(p.cols()) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParallaxRandomPoints)->Arg(256)->Arg(2000)->Arg(20000);

void BM_ParallaxDistorted(benchmark::State& state) {
  vision::StereoRigParams params;
  params.intrinsics.k1 = -0.05;
  params.intrinsics.k2 = 0.01;
  params.intrinsics.p1 = 1e-3;
  const vision::StereoRig rig(params);
  const Eigen::Matrix3Xd p = random_points(2000);
  vision::ParallaxWorkspace ws;
  vision::ObstacleParallax out;
  for (auto _ : state) {
    vision::compute_parallax(rig, Vec4(0, 0, 0, 0), p, ws, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(p.cols()) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParallaxDistorted);

// The per-point reference through pixels and atan2 (not the hot path).
void BM_ParallaxReferencePerPoint(benchmark::State& state) {
  const vision::StereoRig rig;
  const Eigen::Matrix3Xd p = random_points(2000);
  for (auto _ : state) {
    double best = 0;
    for (Eigen::Index j = 0; j < p.cols(); ++j)
      best = std::max(best, vision::point_parallax(rig, Vec4(0, 0, 0, 0), p.col(j)).theta_h);
    benchmark::DoNotOptimize(best);
  }
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(p.cols()) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParallaxReferencePerPoint);

// The same computation as compute_parallax (no distortion, no window) written
// with Eigen array expressions, for comparison with the library's loop.
struct EigenArrayScratch {
  Eigen::ArrayXd x, y, z, inv, xa, xb, yh, key, t1, t2;
  explicit EigenArrayScratch(Eigen::Index n)
      : x(n), y(n), z(n), inv(n), xa(n), xb(n), yh(n), key(n), t1(n), t2(n) {}
};

double eigen_array_theta_h(const vision::StereoRig& rig, const Eigen::Matrix3Xd& p,
                           EigenArrayScratch& s) {
  const auto& k = rig.intrinsics();
  const double hb = 0.5 * rig.params().baseline_h,
               b2 = rig.params().baseline_h * rig.params().baseline_h;
  const double u2 = rig.params().max_visible_distance * rig.params().max_visible_distance;
  const double inf = std::numeric_limits<double>::infinity();
  s.x = p.row(0).transpose().array() - rig.params().mount_x;
  s.y = p.row(1).transpose().array();
  s.z = p.row(2).transpose().array();
  s.inv = s.x.inverse();
  s.xa = (hb - s.y) * s.inv;
  s.xb = (-hb - s.y) * s.inv;
  s.yh = -s.z * s.inv;
  s.t1 = 1.0 + s.yh.square();
  s.t2 = s.xa * s.xb + s.t1;
  s.key = s.t2 * s.t2.abs() / (b2 * s.inv.square() * s.t1);
  // Masking needs select, which Eigen 3.4 does not vectorise.
  s.t1 = k.cx + k.f_px * s.xa;
  s.t2 = k.cx + k.f_px * s.xb;
  s.key = ((s.x > 0) && (s.x.square() + s.y.square() + s.z.square() <= u2) && (s.t1 >= 0) &&
           (s.t1 < k.width) && (s.t2 >= 0) && (s.t2 < k.width) && (k.cy + k.f_px * s.yh >= 0) &&
           (k.cy + k.f_px * s.yh < k.height))
              .select(s.key, inf);
  const double best = s.key.minCoeff();
  return best < inf ? std::atan2(1.0, std::copysign(std::sqrt(std::abs(best)), best)) : 0.0;
}

void BM_ParallaxEigenArrays(benchmark::State& state) {
  const vision::StereoRig rig;
  const Eigen::Matrix3Xd p = random_points(2000);
  EigenArrayScratch s(p.cols());
  for (auto _ : state) benchmark::DoNotOptimize(eigen_array_theta_h(rig, p, s));
  vision::ParallaxWorkspace ws;
  vision::ObstacleParallax out;
  vision::StereoRigParams no_window;
  no_window.window = vision::ParallaxWindow::none;
  vision::compute_parallax(vision::StereoRig(no_window), Vec4(0, 0, 0, 0), p, ws, out);
  state.counters["abs_diff_vs_library"] = std::abs(eigen_array_theta_h(rig, p, s) - out.theta_h);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(p.cols()) * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParallaxEigenArrays);

void BM_SonarPaperScenario(benchmark::State& state) {
  const vision::Sonar sonar;
  const std::vector<ObstacleShape> obstacles = paper_obstacles();
  for (auto _ : state) benchmark::DoNotOptimize(sonar.measure(kPose, obstacles));
  const vision::SonarReading r = sonar.measure(kPose, obstacles);
  state.counters["range_m"] = r.range;
  state.counters["obstacle"] = r.obstacle;
}
BENCHMARK(BM_SonarPaperScenario);

// One column whose nearest in-cone point is on the cone surface (the slow path).
void BM_SonarColumnConeBoundary(benchmark::State& state) {
  const ObstacleShape c = ObstacleShape::column(Vec3(5.0, 2.0, -2.5), 1.0, 2.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(vision::cone_range(c, Vec3(0, 0, 0), 0.0, auvplan::deg_to_rad(15.0)));
  state.counters["range_m"] = vision::cone_range(c, Vec3(0, 0, 0), 0.0, auvplan::deg_to_rad(15.0));
}
BENCHMARK(BM_SonarColumnConeBoundary);

}  // namespace

BENCHMARK_MAIN();
