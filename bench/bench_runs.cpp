// Where a training run of the shipped `ours` preset (configs/paper.yaml) spends its time:
// one environment step of its env (general observation, paper scenario, survey and
// predictor), one gradient step of its learner (twin 128-128 critics, batch 128, delayed
// actor), and one validation episode. With update_every = gradient_steps = 50 a run takes one
// gradient step per env step, so env step + gradient step is the cost per training step.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "auvplan/core/rng.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_policy.hpp"
#include "auvplan/rl/replay_buffer.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"

namespace {

using namespace auvplan;

struct Shipped {
  io::RunConfig config = io::load_config(std::string(AUVPLAN_SOURCE_DIR) + "/configs/paper.yaml");
  io::ScenarioFile scenario = io::load_scenario(config.scenario_path);
  env::TrainingEnv make_env() const {
    return env::TrainingEnv(config.vehicle, config.env, runs::fixed_source(scenario));
  }
};

void BM_ShippedEnvStep(benchmark::State& state) {
  const Shipped s;
  env::TrainingEnv env = s.make_env();
  Eigen::VectorXf obs(env.observation_size()), action(4);
  std::uint64_t seed = 1;
  env.reset(seed, obs);
  // Forward with some yaw: the vehicle meets obstacles and the episode ends now and then,
  // so resets (survey and predictor fit) are in the average as they are in training.
  action << 40.0f, 0.0f, 5.0f, 6.0f;
  for (auto _ : state) {
    if (env.step(action, obs).done()) env.reset(++seed, obs);
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ShippedEnvStep)->Unit(benchmark::kMicrosecond);

void BM_ShippedGradientStep(benchmark::State& state) {
  const Shipped s;
  const env::TrainingEnv env = s.make_env();
  rl::DdpgAgent agent(s.config.ddpg, env.observation_size(), env.action_low(), env.action_high());
  rl::Batch batch;
  batch.resize(env.observation_size(), env.action_size(), s.config.ddpg.batch_size);
  Rng rng(7);
  auto fill = [&](Eigen::MatrixXf& m, double lo, double hi) {
    for (Eigen::Index i = 0; i < m.size(); ++i)
      m.data()[i] = static_cast<float>(lo + (hi - lo) * rng.uniform());
  };
  fill(batch.obs, -2.0, 2.0);
  fill(batch.next_obs, -2.0, 2.0);
  fill(batch.action, -80.0, 80.0);
  fill(batch.reward, -0.1, 0.0);
  batch.done.setZero();
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(batch).critic_loss);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ShippedGradientStep)->Unit(benchmark::kMicrosecond);

// One validation episode of an untrained policy (it runs to a collision or k_m).
void BM_ShippedValidationEpisode(benchmark::State& state) {
  const Shipped s;
  env::TrainingEnv env = s.make_env();
  rl::DdpgAgent agent(s.config.ddpg, env.observation_size(), env.action_low(), env.action_high());
  const std::unique_ptr<rl::Policy> policy = std::make_unique<rl::DdpgPolicy>(agent.policy());
  int i = 0;
  long steps = 0;
  for (auto _ : state) {
    const runs::EvaluatedEpisode ep =
        runs::evaluate_episode(*policy, env, runs::validation_seed(1, i++));
    steps += static_cast<long>(ep.log.rows.size()) - 1;
  }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_ShippedValidationEpisode)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
