// Hot paths of the rl module: replay sampling at DDPG batch sizes (AUV-sized
// and Pendulum-sized transitions), replay add, noise and Pendulum steps.

#include <benchmark/benchmark.h>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ornstein_uhlenbeck_noise.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "auvplan/rl/replay_buffer.hpp"

namespace {

using auvplan::Rng;
using auvplan::rl::Batch;
using auvplan::rl::ReplayBuffer;

// Fills a buffer to capacity with random transitions, so that every page is
// touched and sampling sees the memory traffic of a full buffer.
ReplayBuffer filled(int obs_dim, int act_dim, Eigen::Index capacity) {
  ReplayBuffer rb(obs_dim, act_dim, capacity);
  Rng rng(1);
  Eigen::VectorXf obs(obs_dim), next(obs_dim), act(act_dim);
  for (Eigen::Index i = 0; i < capacity; ++i) {
    for (int r = 0; r < obs_dim; ++r)
      obs(r) = static_cast<float>(rng.uniform()), next(r) = obs(r) + 1.0f;
    for (int r = 0; r < act_dim; ++r) act(r) = static_cast<float>(rng.uniform());
    rb.add(obs, act, rng.uniform(), next, rng.uniform() < 0.01);
  }
  return rb;
}

// Args: observation size, action size, batch, capacity.
void BM_ReplaySample(benchmark::State& state) {
  const auto obs_dim = static_cast<int>(state.range(0));
  const auto act_dim = static_cast<int>(state.range(1));
  const Eigen::Index batch = state.range(2);
  const ReplayBuffer rb = filled(obs_dim, act_dim, state.range(3));
  Rng rng(7);
  Batch b;
  rb.sample(batch, rng, b);
  for (auto _ : state) {
    rb.sample(batch, rng, b);
    benchmark::DoNotOptimize(b.obs.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * batch);
}
BENCHMARK(BM_ReplaySample)
    ->ArgNames({"obs", "act", "batch", "capacity"})
    ->Args({10, 4, 128, 1'000'000})
    ->Args({10, 4, 128, 10'000})
    ->Args({3, 1, 100, 1'000'000})
    ->Args({3, 1, 100, 10'000});

void BM_ReplayAdd(benchmark::State& state) {
  ReplayBuffer rb(10, 4, 100'000);
  const Eigen::VectorXf obs = Eigen::VectorXf::Random(10), next = Eigen::VectorXf::Random(10);
  const Eigen::VectorXf act = Eigen::VectorXf::Random(4);
  double r = 0;
  for (auto _ : state) {
    rb.add(obs, act, r, next, false);
    r += 1.0;
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ReplayAdd);

void BM_PendulumStep(benchmark::State& state) {
  auvplan::rl::Pendulum env;
  Eigen::VectorXf obs(3), next(3), act(1);
  env.reset(1, obs);
  std::uint64_t episode = 1;
  for (auto _ : state) {
    act(0) = -obs(2);
    const auvplan::rl::StepOutcome o = env.step(act, next);
    obs.swap(next);
    benchmark::DoNotOptimize(o.reward);
    if (o.done()) {
      state.PauseTiming();
      env.reset(++episode, obs);
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_PendulumStep);

void BM_OrnsteinUhlenbeckSample(benchmark::State& state) {
  const auto dim = static_cast<int>(state.range(0));
  auvplan::rl::OrnsteinUhlenbeckNoise ou(auvplan::rl::NoiseParams{}, Eigen::VectorXd::Ones(dim), 3);
  Eigen::VectorXf out(dim);
  for (auto _ : state) {
    ou.sample(out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_OrnsteinUhlenbeckSample)->Arg(1)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
