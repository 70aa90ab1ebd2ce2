// Rendering costs of the viz module on the synthetic paper scene.
//   build-viz/bench/bench_viz --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <filesystem>

#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/video.hpp"
#include "viz/synthetic.hpp"

namespace {

using namespace auvplan::viz;

void BM_NiceTicks(benchmark::State& state) {
  double lo = 0.0;
  for (auto _ : state) {
    Ticks t = nice_ticks(lo, lo + 9.7, 5);
    benchmark::DoNotOptimize(t);
    lo += 1e-3;
  }
}
BENCHMARK(BM_NiceTicks);

void BM_RenderEpisode(benchmark::State& state) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  const EpisodeView e = test::synthetic_episode(s, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Figure f = render_episode(s, e, &h);
    benchmark::DoNotOptimize(f.image.bgr.data());
  }
}
BENCHMARK(BM_RenderEpisode)->Arg(300)->Arg(3000)->Unit(benchmark::kMillisecond);

void BM_RenderSnrMap(benchmark::State& state) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  SnrMapOptions o;
  o.threshold_db = 35.0;
  for (auto _ : state) {
    Figure f = render_snr_map(s, h, o);
    benchmark::DoNotOptimize(f.image.bgr.data());
  }
}
BENCHMARK(BM_RenderSnrMap)->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& state) {
  const SceneView s = test::paper_scene();
  const Figure f = render_episode(s, test::synthetic_episode(s), nullptr);
  for (auto _ : state) {
    std::vector<std::uint8_t> png = encode_png(f.image);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

// One 1280 x 720 mp4v video of 100 frames per iteration; the rate counter is frames per second.
void BM_WriteEpisodeVideo(benchmark::State& state) {
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s);
  const EpisodeView e = test::synthetic_episode(s, 100);
  const std::string path =
      (std::filesystem::temp_directory_path() / "auvplan_bench_viz.mp4").string();
  int frames = 0;
  for (auto _ : state) frames += write_episode_video(path, s, e, &h).frames;
  std::filesystem::remove(path);
  state.counters["frames/s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WriteEpisodeVideo)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
