// Benchmarks of the nn module at DDPG shapes: actor obs -> 256 -> 256 -> act (tanh),
// critic [obs; act] -> 256 -> 256 -> 1, batch 128, float, single thread.
//
//   cmake --build build-nn --target bench_nn && build-nn/bench/bench_nn
//
// BM_DdpgStep is one full DDPG gradient step written with the nn primitives (target
// actor/critic forward, critic MSE step, actor step through the critic's action rows,
// two Adam steps, two soft updates). BM_DdpgStepGemmOnly issues exactly the matrix
// products of that step, at the same shapes, through the same kernel path: the ratio
// of the two is the overhead of everything that is not a GEMM. BM_DdpgStepEigenProducts
// does the same products with plain Eigen expressions, for reference.
// Counters: FLOP/s counts 2 m n k per product (matrix products only).

// gemm.hpp first: it brings in Eigen with a diagnostic guard (see there).
// clang-format off
#include "nn/gemm.hpp"
// clang-format on

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <ctime>
#include <string>
#include <vector>

#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/loss.hpp"
#include "auvplan/nn/mlp.hpp"
#include "auvplan/nn/soft_update.hpp"

namespace {

using namespace auvplan;
using namespace auvplan::nn;
using Eigen::Index;
using Eigen::MatrixXf;
using Eigen::VectorXf;

// Observation width as in shared/bench/ddpg_torch_reference.py (--s 11 --a 4).
constexpr int kObs = 11;
constexpr int kAct = 4;
constexpr int kHidden = 256;
constexpr int kBatch = 128;

MlpSpec actor_spec() {
  MlpSpec s;
  s.input = kObs;
  s.hidden = {kHidden, kHidden};
  s.output = kAct;
  s.hidden_act = Activation::relu;
  s.output_act = Activation::tanh;
  return s;
}

MlpSpec critic_spec() {
  MlpSpec s;
  s.input = kObs + kAct;
  s.hidden = {kHidden, kHidden};
  s.output = 1;
  s.hidden_act = Activation::relu;
  s.output_act = Activation::linear;
  return s;
}

MatrixXf random(Rng& rng, Index r, Index c) {
  MatrixXf m(r, c);
  for (Index i = 0; i < m.size(); ++i) m(i) = static_cast<float>(rng.uniform(-1.0, 1.0));
  return m;
}

// Multiply-adds x 2 of a forward pass of `net` on `batch` columns.
double forward_flops(const Mlp& net, Index batch) {
  double f = 0;
  for (int l = 0; l < net.num_layers(); ++l)
    f += 2.0 * net.layer_inputs(l) * net.layer_outputs(l) * batch;
  return f;
}

void set_flops(benchmark::State& state, double flops_per_iteration) {
  state.counters["FLOP/s"] =
      benchmark::Counter(flops_per_iteration, benchmark::Counter::kIsIterationInvariantRate,
                         benchmark::Counter::kIs1000);
}

// ---- forward + backward of one network -------------------------------------------------

void forward_backward(benchmark::State& state, const MlpSpec& spec) {
  const Index batch = state.range(0);
  const Mlp net(spec, 1);
  Rng rng(2);
  const MatrixXf X = random(rng, spec.input, batch), dY = random(rng, spec.output, batch);
  MlpWorkspace ws(net, batch);
  VectorXf grad = net.zero_gradient();
  for (auto _ : state) {
    net.forward(X, ws);
    net.backward(dY, ws, &grad, nullptr);
    benchmark::DoNotOptimize(grad.data());
    benchmark::ClobberMemory();
  }
  // forward + dW of every layer + dX of layers 2..L
  const double f = forward_flops(net, batch);
  set_flops(state, 3.0 * f - 2.0 * spec.input * spec.hidden[0] * double(batch));
}

void BM_CriticForwardBackward(benchmark::State& state) { forward_backward(state, critic_spec()); }
void BM_ActorForwardBackward(benchmark::State& state) { forward_backward(state, actor_spec()); }
BENCHMARK(BM_CriticForwardBackward)->Arg(kBatch);
BENCHMARK(BM_ActorForwardBackward)->Arg(kBatch);

void BM_CriticForward(benchmark::State& state) {
  const Index batch = state.range(0);
  const Mlp net(critic_spec(), 1);
  Rng rng(2);
  const MatrixXf X = random(rng, net.input_size(), batch);
  MlpWorkspace ws(net, batch);
  for (auto _ : state) {
    net.forward(X, ws);
    benchmark::DoNotOptimize(ws.output().data());
    benchmark::ClobberMemory();
  }
  set_flops(state, forward_flops(net, batch));
}
BENCHMARK(BM_CriticForward)->Arg(kBatch);

// ---- single-state inference ------------------------------------------------------------

void BM_ActorInfer(benchmark::State& state) {
  const Mlp net(actor_spec(), 1);
  Rng rng(3);
  const VectorXf x = random(rng, kObs, 1);
  VectorXf y(kAct);
  MlpWorkspace ws;
  net.infer(x, y, ws);
  for (auto _ : state) {
    net.infer(x, y, ws);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  set_flops(state, forward_flops(net, 1));
}
BENCHMARK(BM_ActorInfer);

// ---- optimiser and target update -------------------------------------------------------

void BM_AdamStep(benchmark::State& state) {
  const Index n = state.range(0);
  Rng rng(4);
  VectorXf p = random(rng, n, 1), g = random(rng, n, 1);
  Adam adam(AdamParams{}, n);
  for (auto _ : state) {
    adam.step(p, g);
    benchmark::DoNotOptimize(p.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
}
// 70,145 = the critic's parameter count at these shapes (the actor has 69,892).
BENCHMARK(BM_AdamStep)->Arg(Mlp(critic_spec(), 1).num_parameters());

void BM_SoftUpdate(benchmark::State& state) {
  const Index n = state.range(0);
  Rng rng(5);
  VectorXf t = random(rng, n, 1);
  const VectorXf s = random(rng, n, 1);
  for (auto _ : state) {
    soft_update(t, s, 0.005);
    benchmark::DoNotOptimize(t.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_SoftUpdate)->Arg(Mlp(critic_spec(), 1).num_parameters());

// ---- one DDPG gradient step ------------------------------------------------------------

struct Ddpg {
  Mlp actor{actor_spec(), 1};
  Mlp critic{critic_spec(), 2};
  Mlp actor_target = actor, critic_target = critic;
  Adam actor_opt{AdamParams{}, actor.num_parameters()};
  Adam critic_opt{AdamParams{}, critic.num_parameters()};
  MlpWorkspace wa{actor, kBatch}, wt{actor, kBatch}, wc{critic, kBatch};
  VectorXf g_actor = actor.zero_gradient(), g_critic = critic.zero_gradient();
  MatrixXf s, a, s2, r, done, y, dq, da;
  MatrixXf dq_actor = MatrixXf::Constant(1, kBatch, -1.0f / kBatch);

  Ddpg() {
    Rng rng(6);
    s = random(rng, kObs, kBatch);
    a = random(rng, kAct, kBatch);
    s2 = random(rng, kObs, kBatch);
    r = random(rng, 1, kBatch);
    done = MatrixXf::Zero(1, kBatch);
    y = MatrixXf::Zero(1, kBatch);
    dq = MatrixXf::Zero(1, kBatch);
    da = MatrixXf::Zero(kAct, kBatch);
  }

  // fused = true: Adam and the Polyak update in one pass (step_and_soft_update);
  // false: Adam::step then soft_update, as two passes.
  void step(bool fused) {
    // y = r + gamma (1 - d) Q'(s', pi'(s'))
    actor_target.forward(s2, wt);
    wc.prepare(critic_target, kBatch);
    wc.input().topRows(kObs) = s2;
    wc.input().bottomRows(kAct) = wt.output();
    critic_target.forward(wc);
    y.array() = r.array() + 0.99f * (1.0f - done.array()) * wc.output().array();
    // critic: minimise mean (Q(s, a) - y)^2, then w' <- rho w + (1 - rho) w' (32)
    wc.prepare(critic, kBatch);
    wc.input().topRows(kObs) = s;
    wc.input().bottomRows(kAct) = a;
    critic.forward(wc);
    mse_loss(wc.output(), y, &dq);
    critic.backward(dq, wc, &g_critic, nullptr);
    if (fused) {
      critic_opt.step_and_soft_update(critic.mutable_parameters(), g_critic,
                                      critic_target.mutable_parameters(), 0.005);
    } else {
      critic_opt.step(critic.mutable_parameters(), g_critic);
      soft_update(critic_target, critic, 0.005);
    }
    // actor: minimise -mean Q(s, pi(s)) through the critic's action rows, then (33)
    actor.forward(s, wa);
    wc.prepare(critic, kBatch);
    wc.input().topRows(kObs) = s;
    wc.input().bottomRows(kAct) = wa.output();
    critic.forward(wc);
    critic.backward_input_rows(dq_actor, wc, kObs, kAct, &da, nullptr);
    actor.backward(da, wa, &g_actor, nullptr);
    if (fused) {
      actor_opt.step_and_soft_update(actor.mutable_parameters(), g_actor,
                                     actor_target.mutable_parameters(), 0.005);
    } else {
      actor_opt.step(actor.mutable_parameters(), g_actor);
      soft_update(actor_target, actor, 0.005);
    }
  }
};

// The matrix products of Ddpg::step, in order, on the same memory: the four networks'
// weights, the three workspaces' activation buffers and the two gradient buffers (the
// backward scratch, private to MlpWorkspace, is mirrored by two buffers per workspace).
// Every product is C = op(A) op(B) through nn::detail::gemm, the library's kernel path.
class DdpgProducts {
 public:
  explicit DdpgProducts(Ddpg& d) : arena_{pa_, pb_, pt_} {
    for (auto& sc : scratch_)
      for (auto& m : sc) m = MatrixXf::Zero(kHidden, kBatch);
    forward(d.actor_target, d.wt);
    forward(d.critic_target, d.wc);
    forward(d.critic, d.wc);
    backward(d.critic, d.wc, 2, d.dq.data(), &d.g_critic, -1, 0);
    forward(d.actor, d.wa);
    forward(d.critic, d.wc);
    backward(d.critic, d.wc, 2, d.dq_actor.data(), nullptr, kObs, kAct);
    backward(d.actor, d.wa, 0, d.da.data(), &d.g_actor, -1, 0);
  }

  void run() {
    for (const Call& c : calls_) nn::detail::gemm(c.a, c.b, c.c, c.ldc, 1.0f, false, arena_);
  }

  double flops() const {
    double f = 0;
    for (const Call& c : calls_)
      f += 2.0 * double(c.a.op_rows()) * double(c.b.op_cols()) * double(c.a.op_cols());
    return f;
  }
  std::size_t count() const { return calls_.size(); }

 private:
  using Op = nn::detail::GemmOperand<float>;
  struct Call {
    Op a, b;
    float* c;
    Index ldc;
  };

  static float* act(MlpWorkspace& ws, int l) { return const_cast<float*>(ws.activation(l).data()); }

  void forward(const Mlp& net, MlpWorkspace& ws) {
    for (int l = 0; l < net.num_layers(); ++l) {
      const Index in = net.layer_inputs(l), out = net.layer_outputs(l);
      calls_.push_back(
          {{net.W(l).data(), out, in, out}, {act(ws, l), in, kBatch, in}, act(ws, l + 1), out});
    }
  }

  // Mirrors MlpT::backward_impl: dW_l = dZ_l A_{l-1}^T, G_{l-1} = W_l^T dZ_l, and for the
  // first layer either nothing or the input-row slice.
  void backward(const Mlp& net, MlpWorkspace& ws, int scratch_set, const float* dy, VectorXf* grad,
                Index slice_begin, Index slice_rows) {
    const float* dz = dy;
    int cur = -1;
    for (int l = net.num_layers() - 1; l >= 0; --l) {
      const Index in = net.layer_inputs(l), out = net.layer_outputs(l);
      const Op dZ{dz, out, kBatch, out};
      if (grad != nullptr)
        calls_.push_back(
            {dZ, {act(ws, l), in, kBatch, in, true}, grad->data() + net.weight_offset(l), out});
      if (l > 0) {
        const int next = cur == 0 ? 1 : 0;
        float* g =
            scratch_[static_cast<std::size_t>(scratch_set)][static_cast<std::size_t>(next)].data();
        calls_.push_back({{net.W(l).data(), out, in, out, true}, dZ, g, in});
        dz = g;
        cur = next;
      } else if (slice_rows > 0) {
        calls_.push_back({{net.W(l).data() + slice_begin * out, out, slice_rows, out, true},
                          dZ,
                          slice_.data(),
                          slice_rows});
      }
    }
  }

  std::vector<Call> calls_;
  std::array<std::array<MatrixXf, 2>, 3> scratch_;
  MatrixXf slice_ = MatrixXf::Zero(kAct, kBatch);
  VectorXf pa_, pb_, pt_;
  nn::detail::GemmArena<float> arena_;
};

void BM_DdpgStep(benchmark::State& state) {
  const bool fused = state.range(0) != 0;
  Ddpg d;
  d.step(fused);
  for (auto _ : state) {
    d.step(fused);
    benchmark::ClobberMemory();
  }
  set_flops(state, DdpgProducts(d).flops());
  state.counters["params"] = double(d.actor.num_parameters() + d.critic.num_parameters());
}
// Arg 1: Adam fused with the soft update (step_and_soft_update); 0: separate passes.
BENCHMARK(BM_DdpgStep)->Arg(1)->Arg(0);

void BM_DdpgStepGemmOnly(benchmark::State& state) {
  Ddpg d;
  d.step(true);
  DdpgProducts products(d);
  products.run();
  for (auto _ : state) {
    products.run();
    benchmark::ClobberMemory();
  }
  set_flops(state, products.flops());
  state.counters["products"] = double(products.count());
}
BENCHMARK(BM_DdpgStepGemmOnly);

// Robust ratio on a shared machine: alternate one DDPG step and its products alone, time
// each with the thread's CPU clock and compare the fastest of each kind. The minimum of
// many runs is what the code costs when no other process disturbs caches or the core.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void BM_DdpgStepOverGemmRatio(benchmark::State& state) {
  Ddpg d;
  d.step(true);
  DdpgProducts products(d);
  products.run();
  double best_step = 1e30, best_gemm = 1e30;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    d.step(true);
    const double t1 = thread_seconds();
    products.run();
    const double t2 = thread_seconds();
    benchmark::ClobberMemory();
    best_step = std::min(best_step, t1 - t0);
    best_gemm = std::min(best_gemm, t2 - t1);
  }
  state.counters["step_min_us"] = best_step * 1e6;
  state.counters["gemm_min_us"] = best_gemm * 1e6;
  state.counters["ratio"] = best_step / best_gemm;
}
BENCHMARK(BM_DdpgStepOverGemmRatio)->MinTime(5.0);

// The same shapes with plain Eigen products on private operands (no memory reuse), for
// reference: what `C.noalias() = A * B` achieves without the arena.
void BM_DdpgStepEigenProducts(benchmark::State& state) {
  Ddpg d;
  d.step(true);
  const DdpgProducts products(d);
  struct Shape {
    Index m, n, k;
    bool ta, tb;
  };
  std::vector<MatrixXf> as, bs, cs;
  std::vector<Shape> shapes;
  Rng rng(7);
  // The shapes of DdpgProducts, in order (checked against it by count and FLOPs below).
  const Index B = kBatch, H = kHidden, S = kObs, A = kAct, C = kObs + kAct;
  auto fwd = [&](Index in, Index out) {
    shapes.push_back({H, B, in, false, false});
    shapes.push_back({H, B, H, false, false});
    shapes.push_back({out, B, H, false, false});
  };
  fwd(S, A);
  fwd(C, 1);
  fwd(C, 1);
  shapes.insert(shapes.end(), {{1, H, B, false, true},
                               {H, B, 1, true, false},
                               {H, H, B, false, true},
                               {H, B, H, true, false},
                               {H, C, B, false, true}});
  fwd(S, A);
  fwd(C, 1);
  shapes.insert(shapes.end(),
                {{H, B, 1, true, false}, {H, B, H, true, false}, {A, B, H, true, false}});
  shapes.insert(shapes.end(), {{A, H, B, false, true},
                               {H, B, A, true, false},
                               {H, H, B, false, true},
                               {H, B, H, true, false},
                               {H, S, B, false, true}});
  double flops = 0;
  for (const Shape& p : shapes) {
    as.push_back(p.ta ? random(rng, p.k, p.m) : random(rng, p.m, p.k));
    bs.push_back(p.tb ? random(rng, p.n, p.k) : random(rng, p.k, p.n));
    cs.push_back(MatrixXf::Zero(p.m, p.n));
    flops += 2.0 * double(p.m) * double(p.n) * double(p.k);
  }
  if (shapes.size() != products.count() || flops != products.flops()) {
    state.SkipWithError("shape list out of sync with DdpgProducts");
    return;
  }
  auto run = [&] {
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Shape& p = shapes[i];
      if (!p.ta && !p.tb) cs[i].noalias() = as[i] * bs[i];
      if (!p.ta && p.tb) cs[i].noalias() = as[i] * bs[i].transpose();
      if (p.ta && !p.tb) cs[i].noalias() = as[i].transpose() * bs[i];
    }
  };
  run();
  for (auto _ : state) {
    run();
    benchmark::ClobberMemory();
  }
  set_flops(state, flops);
}
BENCHMARK(BM_DdpgStepEigenProducts);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("eigen_simd", Eigen::SimdInstructionSetsInUse());
  benchmark::AddCustomContext("eigen_threads", std::to_string(Eigen::nbThreads()));
#ifdef _OPENMP
  benchmark::AddCustomContext("openmp", "on");
#else
  benchmark::AddCustomContext("openmp", "off");
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
