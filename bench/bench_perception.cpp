// Benchmarks of the perception module: the four cameras' pictures of the paper scenario
// (Sec. IV-A), obstacle detection in one picture, and a pair's detection and matching, at the
// rig's 640 x 480 and at 320 x 240, at the bench pose and over 100 random poses; and the whole
// step (BM_PerceptionStep), issue 15's target: render + detect + match of all four cameras at
// 320 x 240 in 2 ms. Run:
//   build/bench/bench_perception --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <array>
#include <numbers>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/perception/detect.hpp"
#include "auvplan/perception/render.hpp"
#include "auvplan/perception/shape_fit.hpp"

namespace {

namespace perception = auvplan::perception;
namespace vision = auvplan::vision;

const auvplan::Vec4 kPose(2.0, 6.0, -2.0, 0.0);

vision::StereoRig rig_of_width(int width) {
  vision::StereoRigParams p;
  const double scale = width / 640.0;
  p.intrinsics.width = width;
  p.intrinsics.height = static_cast<int>(480 * scale);
  p.intrinsics.f_px *= scale;
  p.intrinsics.cx *= scale;
  p.intrinsics.cy *= scale;
  return vision::StereoRig(p);
}

const auvplan::world::ScenarioParams& paper_scene() {
  static const auvplan::io::ScenarioFile f =
      auvplan::io::load_scenario(AUVPLAN_SOURCE_DIR "/configs/scenarios/paper_sim.yaml");
  return f.scenario;
}

// Into the same four views each time, as the env renders (render_rig's fresh views would
// add four pictures' allocation and zeroing per call).
void BM_RenderFourCameras(benchmark::State& state) {
  const perception::Renderer renderer(rig_of_width(static_cast<int>(state.range(0))));
  std::array<perception::RenderedView, 4> views;
  const vision::Camera cams[] = {vision::Camera::a, vision::Camera::b, vision::Camera::c,
                                 vision::Camera::d};
  for (auto _ : state) {
    auvplan::Rng rng(1);
    for (std::size_t i = 0; i < 4; ++i)
      renderer.render(paper_scene(), kPose, cams[i], rng, views[i]);
    benchmark::DoNotOptimize(views);
  }
  state.SetItemsProcessed(state.iterations() * 4);  // pictures
}
BENCHMARK(BM_RenderFourCameras)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

using RigViews = std::array<perception::RenderedView, 4>;

// Both pairs of one pose's four pictures detected and matched, with `shapes` the shapes
// fitted to the matches too (ParallaxModel::shapes).
void measure_both_pairs(const vision::StereoRig& rig, const RigViews& views, bool shapes = false) {
  auto h = perception::measure_pair(rig, vision::StereoPair::horizontal, views[0].image,
                                    views[1].image, {}, {}, shapes);
  auto v = perception::measure_pair(rig, vision::StereoPair::vertical, views[2].image,
                                    views[3].image, {}, {}, shapes);
  if (shapes) perception::fit_shapes(rig, h, v);
  benchmark::DoNotOptimize(h);
  benchmark::DoNotOptimize(v);
}

// Detection and matching of both pairs, one pose's four pictures per iteration in turn.
void detect_and_match(benchmark::State& state, const vision::StereoRig& rig,
                      const std::vector<RigViews>& poses) {
  std::size_t k = 0;
  for (auto _ : state) measure_both_pairs(rig, poses[k++ % poses.size()]);
  state.SetItemsProcessed(state.iterations() * 4);
}

void BM_DetectAndMatchBothPairs(benchmark::State& state) {
  const vision::StereoRig rig = rig_of_width(static_cast<int>(state.range(0)));
  const perception::Renderer renderer(rig);
  detect_and_match(state, rig, {perception::render_rig(renderer, paper_scene(), kPose, 1)});
}
BENCHMARK(BM_DetectAndMatchBothPairs)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

// The same over the four pictures of 100 poses drawn as perception-accuracy draws them
// (uniform in the vehicle's bounds, heading uniform), one pose per iteration in turn. The bench
// pose shows obstacles across the whole picture; at most poses they fill a part of it, and the
// detector's passes after the mask keep to that part.
std::vector<auvplan::Vec4> random_poses() {
  const auto& bounds = paper_scene().bounds;
  auvplan::Rng rng(7);
  std::vector<auvplan::Vec4> poses;
  for (int i = 0; i < 100; ++i)
    poses.emplace_back(rng.uniform(bounds.min.x(), bounds.max.x()),
                       rng.uniform(bounds.min.y(), bounds.max.y()),
                       rng.uniform(bounds.min.z(), bounds.max.z()),
                       rng.uniform(-std::numbers::pi, std::numbers::pi));
  return poses;
}

void BM_DetectAndMatchRandomPoses(benchmark::State& state) {
  const vision::StereoRig rig = rig_of_width(static_cast<int>(state.range(0)));
  const perception::Renderer renderer(rig);
  std::vector<RigViews> poses;
  std::uint64_t seed = 0;
  for (const auvplan::Vec4& eta : random_poses())
    poses.push_back(perception::render_rig(renderer, paper_scene(), eta, seed++));
  detect_and_match(state, rig, poses);
}
BENCHMARK(BM_DetectAndMatchRandomPoses)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

// Issue 15's perception step as the target states it: render the four cameras, then detect
// and match both pairs, at the random poses above in turn (first Arg 1) or at the bench pose
// (0); the second Arg 1 fits the shapes too (cameras.parallax_model: shapes).
void BM_PerceptionStep(benchmark::State& state) {
  const vision::StereoRig rig = rig_of_width(320);
  const perception::Renderer renderer(rig);
  const std::vector<auvplan::Vec4> poses =
      state.range(0) == 1 ? random_poses() : std::vector<auvplan::Vec4>{kPose};
  RigViews views;
  const vision::Camera cams[] = {vision::Camera::a, vision::Camera::b, vision::Camera::c,
                                 vision::Camera::d};
  std::size_t k = 0;
  for (auto _ : state) {
    const auvplan::Vec4& eta = poses[k++ % poses.size()];
    auvplan::Rng rng(k);
    for (std::size_t i = 0; i < 4; ++i) renderer.render(paper_scene(), eta, cams[i], rng, views[i]);
    measure_both_pairs(rig, views, state.range(1) == 1);
  }
  state.SetItemsProcessed(state.iterations());  // perception steps
}
BENCHMARK(BM_PerceptionStep)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
