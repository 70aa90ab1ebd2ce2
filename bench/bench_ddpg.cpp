// Speed of the DDPG learner (rl::DdpgAgent, rl::Trainer), single thread, float.
//
//   build-ddpg/bench/bench_ddpg --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Shapes are the torch reference's defaults (/work/shared/bench/ddpg_torch_reference.py):
// observation 11, action 4, actor and critic 256-256 ReLU, batch 128, memory pool of
// 100,000 random transitions.
//  BM_DdpgGradientStep       one step of Algorithm 1 as the trainer runs it: replay sample,
//                            targets (26), critic forward/backward/Adam (25)-(28), actor
//                            forward + critic forward + critic input-row backward + actor
//                            backward/Adam (29)-(31), both soft updates (32)-(33).
//  BM_DdpgStepMatrixProducts only the 28 matrix products of that step, at the same shapes,
//                            through the same kernel (nn::detail::gemm): the bound.
//  BM_DdpgStepOverProducts   alternates the two and reports the ratio of the fastest of
//                            each (thread CPU clock): robust on a shared machine.
//  BM_DdpgActorInference     DdpgAgent::act and DdpgPolicy::act for one state.
//  BM_PendulumTraining20k    Trainer on Pendulum-v1, actor and critic 64-64, batch 100,
//                            one update per env step from step 100, 20,000 env steps.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <ctime>
#include <string>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_agent.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/pendulum.hpp"
#include "auvplan/rl/replay_buffer.hpp"
#include "nn/gemm.hpp"

namespace {

using namespace auvplan;
using namespace auvplan::rl;
using Eigen::Index;
using Eigen::MatrixXf;
using Eigen::VectorXf;

constexpr int kObs = 11;
constexpr int kAct = 4;
constexpr int kHidden = 256;
constexpr int kBatch = 128;
constexpr Index kPool = 100'000;

DdpgParams step_params() {
  DdpgParams p;  // the paper preset: 256-256, N = 128, Adam 1e-3, tau 0.005, OU noise
  p.actor_hidden = {kHidden, kHidden};
  p.critic_hidden = {kHidden, kHidden};
  p.batch_size = kBatch;
  p.replay_capacity = kPool;
  return p;
}

Eigen::VectorXd box_low() { return Eigen::VectorXd::Constant(kAct, -1.0); }
Eigen::VectorXd box_high() { return Eigen::VectorXd::Constant(kAct, 1.0); }

// A full memory pool of random transitions (every page touched), the agent's
// normaliser fed with the same observations.
ReplayBuffer filled_pool(DdpgAgent& agent) {
  ReplayBuffer rb(kObs, kAct, kPool);
  Rng rng(1);
  VectorXf s(kObs), s2(kObs), a(kAct);
  for (Index k = 0; k < kPool; ++k) {
    for (int i = 0; i < kObs; ++i)
      s[i] = static_cast<float>(rng.normal()), s2[i] = static_cast<float>(rng.normal());
    for (int i = 0; i < kAct; ++i) a[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
    rb.add(s, a, rng.normal(), s2, rng.uniform() < 0.01);
    agent.observe(s);
  }
  return rb;
}

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// ---- (a) one gradient step ----------------------------------------------------------

struct StepFixture {
  DdpgAgent agent{step_params(), kObs, box_low(), box_high()};
  ReplayBuffer pool = filled_pool(agent);
  Rng rng{2};
  Batch batch;
  double sink = 0.0;

  StepFixture() {
    for (int k = 0; k < 3; ++k) step();  // sizes every buffer and packing arena
  }
  void step() {
    pool.sample(kBatch, rng, batch);
    sink += agent.update(batch).critic_loss;
  }
};

// ---- (b) the matrix products of that step alone -------------------------------------

// The 28 products of DdpgAgent::update at the agent's shapes, in its order, each
// C = op(A) op(B) through nn::detail::gemm on buffers of the same sizes (four networks'
// weights, two gradients, the actor and critic activation caches, backward scratch).
class StepProducts {
 public:
  StepProducts() : arena_{pa_, pb_, pt_} {
    Rng rng(3);
    for (auto& net : nets_) net.resize(3);
    const std::array<Index, 4> actor_w = {kObs, kHidden, kHidden, kAct};
    const std::array<Index, 4> critic_w = {kObs + kAct, kHidden, kHidden, 1};
    shape(nets_[0], actor_w, rng);   // actor
    shape(nets_[1], actor_w, rng);   // target actor
    shape(nets_[2], critic_w, rng);  // critic
    shape(nets_[3], critic_w, rng);  // target critic
    for (int l = 0; l < 4; ++l) {
      act_a_[static_cast<std::size_t>(l)] =
          random(rng, actor_w[static_cast<std::size_t>(l)], kBatch);
      act_c_[static_cast<std::size_t>(l)] =
          random(rng, critic_w[static_cast<std::size_t>(l)], kBatch);
    }
    for (auto& g : grad_a_) g = random(rng, kHidden, kBatch);
    for (auto& g : grad_c_) g = random(rng, kHidden, kBatch);
    dw_a_ = nets_[0];
    dw_c_ = nets_[2];
    slice_ = random(rng, kAct, kBatch);
    dy_ = random(rng, 1, kBatch);
    da_ = random(rng, kAct, kBatch);

    // Targets: pi'(s'), then Q'(s', a').
    forward(nets_[1], act_a_);
    forward(nets_[3], act_c_);
    // Critic step: Q(s, a), backward with weight gradients, no input gradient.
    forward(nets_[2], act_c_);
    backward(nets_[2], act_c_, grad_c_, dy_.data(), &dw_c_, false);
    // Actor step: pi(s), Q(s, pi(s)), critic input-row backward, actor backward.
    forward(nets_[0], act_a_);
    forward(nets_[2], act_c_);
    backward(nets_[2], act_c_, grad_c_, dy_.data(), nullptr, true);
    backward(nets_[0], act_a_, grad_a_, da_.data(), &dw_a_, false);
    run();
  }

  void run() {
    for (const Call& c : calls_) nn::detail::gemm(c.a, c.b, c.c, c.ldc, 1.0f, false, arena_);
  }
  std::size_t count() const { return calls_.size(); }
  double flops() const {
    double f = 0;
    for (const Call& c : calls_)
      f += 2.0 * double(c.a.op_rows()) * double(c.b.op_cols()) * double(c.a.op_cols());
    return f;
  }

 private:
  using Op = nn::detail::GemmOperand<float>;
  using Net = std::vector<MatrixXf>;  // W_l, out x in
  struct Call {
    Op a, b;
    float* c;
    Index ldc;
  };

  static MatrixXf random(Rng& rng, Index r, Index c) {
    MatrixXf m(r, c);
    for (Index i = 0; i < m.size(); ++i) m(i) = static_cast<float>(rng.uniform(-0.1, 0.1));
    return m;
  }
  static void shape(Net& net, const std::array<Index, 4>& w, Rng& rng) {
    for (std::size_t l = 0; l < 3; ++l) net[l] = random(rng, w[l + 1], w[l]);
  }
  void forward(Net& net, std::array<MatrixXf, 4>& act) {
    for (std::size_t l = 0; l < 3; ++l) {
      MatrixXf& W = net[l];
      calls_.push_back({{W.data(), W.rows(), W.cols(), W.rows()},
                        {act[l].data(), act[l].rows(), kBatch, act[l].rows()},
                        act[l + 1].data(),
                        act[l + 1].rows()});
    }
  }
  // As MlpT::backward_impl: dW_l = dZ_l A_{l-1}^T when weight gradients are wanted,
  // G_{l-1} = W_l^T dZ_l for l > 1, and for l = 1 only the action-row slice if asked.
  void backward(Net& net, std::array<MatrixXf, 4>& act, std::array<MatrixXf, 2>& scratch, float* dy,
                Net* dw, bool action_rows) {
    const float* dz = dy;
    int cur = -1;
    for (int l = 2; l >= 0; --l) {
      const auto ul = static_cast<std::size_t>(l);
      MatrixXf& W = net[ul];
      const Op dZ{dz, W.rows(), kBatch, W.rows()};
      if (dw != nullptr)
        calls_.push_back({dZ,
                          {act[ul].data(), act[ul].rows(), kBatch, act[ul].rows(), true},
                          (*dw)[ul].data(),
                          W.rows()});
      if (l > 0) {
        const int next = cur == 0 ? 1 : 0;
        float* g = scratch[static_cast<std::size_t>(next)].data();
        calls_.push_back({{W.data(), W.rows(), W.cols(), W.rows(), true}, dZ, g, W.cols()});
        dz = g;
        cur = next;
      } else if (action_rows) {
        calls_.push_back({{W.data() + kObs * W.rows(), W.rows(), kAct, W.rows(), true},
                          dZ,
                          slice_.data(),
                          kAct});
      }
    }
  }

  std::array<Net, 4> nets_;
  Net dw_a_, dw_c_;
  std::array<MatrixXf, 4> act_a_, act_c_;
  std::array<MatrixXf, 2> grad_a_, grad_c_;
  MatrixXf slice_, dy_, da_;
  std::vector<Call> calls_;
  VectorXf pa_, pb_, pt_;
  nn::detail::GemmArena<float> arena_;
};

void set_flops(benchmark::State& state, double flops) {
  state.counters["FLOP/s"] = benchmark::Counter(
      flops, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}

void BM_DdpgGradientStep(benchmark::State& state) {
  StepFixture f;
  for (auto _ : state) {
    f.step();
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(f.sink);
  set_flops(state, StepProducts().flops());
  state.counters["params"] =
      double(f.agent.actor().num_parameters() + f.agent.critic().num_parameters());
}
BENCHMARK(BM_DdpgGradientStep);

void BM_DdpgStepMatrixProducts(benchmark::State& state) {
  StepProducts p;
  for (auto _ : state) {
    p.run();
    benchmark::ClobberMemory();
  }
  set_flops(state, p.flops());
  state.counters["products"] = double(p.count());
}
BENCHMARK(BM_DdpgStepMatrixProducts);

// Alternates one gradient step and its products alone; the fastest of many runs of
// each is what the code costs when nothing else disturbs the core and its caches.
void BM_DdpgStepOverProducts(benchmark::State& state) {
  StepFixture f;
  StepProducts p;
  double best_step = 1e30, best_gemm = 1e30;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    f.step();
    const double t1 = thread_seconds();
    p.run();
    const double t2 = thread_seconds();
    benchmark::ClobberMemory();
    best_step = std::min(best_step, t1 - t0);
    best_gemm = std::min(best_gemm, t2 - t1);
  }
  benchmark::DoNotOptimize(f.sink);
  state.counters["step_min_us"] = best_step * 1e6;
  state.counters["products_min_us"] = best_gemm * 1e6;
  state.counters["ratio"] = best_step / best_gemm;
}
BENCHMARK(BM_DdpgStepOverProducts)->MinTime(3.0);

// ---- (c) one action ------------------------------------------------------------------

void BM_DdpgActorInference(benchmark::State& state) {
  const bool policy_object = state.range(0) != 0;
  DdpgAgent agent(step_params(), kObs, box_low(), box_high());
  Rng rng(4);
  VectorXf obs(kObs), action(kAct);
  for (int i = 0; i < kObs; ++i) obs[i] = static_cast<float>(rng.normal());
  DdpgPolicy policy = agent.policy();
  agent.act(obs, false, action);
  policy.act(obs, action);
  for (auto _ : state) {
    if (policy_object)
      policy.act(obs, action);
    else
      agent.act(obs, false, action);
    benchmark::DoNotOptimize(action.data());
    benchmark::ClobberMemory();
  }
}
// Arg 0: DdpgAgent::act (deterministic); 1: DdpgPolicy::act (a loaded policy).
BENCHMARK(BM_DdpgActorInference)->Arg(0)->Arg(1);

// ---- (d) Pendulum training -----------------------------------------------------------

void BM_PendulumTraining20k(benchmark::State& state) {
  DdpgParams p;
  p.actor_hidden = {64, 64};
  p.critic_hidden = {64, 64};
  p.batch_size = 100;
  p.replay_capacity = 20'000;
  p.warmup_episodes = 0;
  p.warmup_steps = 0;  // updates from the first full batch on (step 100): 19,901 updates
  p.warmup_action = WarmupAction::uniform;
  p.update_every = 1;
  p.gradient_steps = 1;
  p.noise.kind = NoiseKind::gaussian;
  p.noise.sigma = 0.1;
  p.normalize_observations = false;
  TrainerParams t;
  t.max_env_steps = 20'000;
  std::int64_t updates = 0;
  for (auto _ : state) {
    Pendulum env;
    DdpgTrainer trainer(p, t, env);
    const TrainResult r = trainer.run();
    updates = r.updates;
    benchmark::DoNotOptimize(trainer.agent().actor().parameters().data());
  }
  state.counters["updates"] = double(updates);
}
BENCHMARK(BM_PendulumTraining20k)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("eigen_simd", Eigen::SimdInstructionSetsInUse());
  benchmark::AddCustomContext("eigen_threads", std::to_string(Eigen::nbThreads()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
