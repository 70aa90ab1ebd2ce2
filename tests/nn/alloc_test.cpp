// No heap allocation in forward / backward / Adam / soft update / infer after warm-up.
//
// Counting only operator new would miss Eigen, whose aligned_malloc calls std::malloc
// directly (its GEMM packing buffers are exactly what we need to catch). So this test
// interposes the C allocation functions of this executable and forwards them to glibc's
// __libc_* entry points; operator new reaches malloc and is counted as well. Sanitizer
// runtimes interpose malloc themselves, so under ASan/TSan the test is skipped.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <map>

#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/loss.hpp"
#include "auvplan/nn/mlp.hpp"
#include "auvplan/nn/soft_update.hpp"
#include "nn/nn_test_util.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AUVPLAN_ALLOC_COUNTING 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define AUVPLAN_ALLOC_COUNTING 0
#endif
#endif
#if !defined(AUVPLAN_ALLOC_COUNTING) && defined(__GLIBC__)
#define AUVPLAN_ALLOC_COUNTING 1
#endif
#ifndef AUVPLAN_ALLOC_COUNTING
#define AUVPLAN_ALLOC_COUNTING 0
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if AUVPLAN_ALLOC_COUNTING
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace auvplan::nn {
namespace {

using Eigen::MatrixXf;
using Eigen::VectorXf;

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

MlpSpec spec_of(int in, int out, Activation act_out) {
  MlpSpec spec;
  spec.input = in;
  spec.hidden = {256, 256};
  spec.output = out;
  spec.output_act = act_out;
  return spec;
}

TEST(NoAllocation, TheCounterSeesEigenAndOperatorNew) {
  if (!AUVPLAN_ALLOC_COUNTING) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  const long before = allocations();
  VectorXf v(100000);
  v.setOnes();
  EXPECT_GT(allocations(), before);
  const long mid = allocations();
  auto* p = new int(3);
  EXPECT_GT(allocations(), mid);
  delete p;
  // An Eigen product into fresh storage at the DDPG shape allocates (packing buffers),
  // which is why MlpT routes its products through a preallocated arena.
  const MatrixXf W = MatrixXf::Ones(256, 256), X = MatrixXf::Ones(256, 128);
  MatrixXf Y(256, 128);
  const long pre = allocations();
  Y.noalias() = W * X;
  EXPECT_GT(allocations(), pre);
  EXPECT_EQ(Y(0, 0), 256.0f);
}

// One DDPG gradient step written with the nn primitives, as the rl module will.
struct DdpgStep {
  static constexpr int kObs = 8, kAct = 4, kBatch = 128;
  Mlp actor{spec_of(kObs, kAct, Activation::tanh), 1};
  Mlp critic{spec_of(kObs + kAct, 1, Activation::linear), 2};
  Mlp actor_target = actor, critic_target = critic;
  Adam actor_opt{AdamParams{}, actor.num_parameters()};
  Adam critic_opt{AdamParams{1e-3, 0.9, 0.999, 1e-8, 10.0}, critic.num_parameters()};
  MlpWorkspace wa, wc, wt;
  VectorXf g_actor = actor.zero_gradient(), g_critic = critic.zero_gradient();
  MatrixXf s, a, s2, r;
  // Caller-side outputs, one set per batch size: an Eigen matrix resized to another size
  // reallocates, and this test is about the library's buffers.
  struct Outputs {
    MatrixXf y, dq, da;
  };
  std::map<int, Outputs> out;
  MatrixXf dq_actor = MatrixXf::Constant(1, kBatch, -1.0f / kBatch);
  VectorXf x = VectorXf::Zero(kObs), act = VectorXf::Zero(kAct);

  DdpgStep() {
    Rng rng(3);
    s = test::random_matrix<float>(rng, kObs, kBatch);
    a = test::random_matrix<float>(rng, kAct, kBatch);
    s2 = test::random_matrix<float>(rng, kObs, kBatch);
    r = test::random_matrix<float>(rng, 1, kBatch);
  }

  void run(int batch) {
    const auto S = s.leftCols(batch), A = a.leftCols(batch), S2 = s2.leftCols(batch);
    auto& [y, dq, da] = out[batch];
    // y = r + gamma Q'(s', pi'(s'))
    actor_target.forward(S2, wt);
    wc.prepare(critic_target, batch);
    wc.input().topRows(kObs) = S2;
    wc.input().bottomRows(kAct) = wt.output();
    critic_target.forward(wc);
    y = r.leftCols(batch) + 0.99f * wc.output();
    // critic: minimise mean (Q(s, a) - y)^2
    wc.prepare(critic, batch);
    wc.input().topRows(kObs) = S;
    wc.input().bottomRows(kAct) = A;
    critic.forward(wc);
    mse_loss(wc.output(), y, &dq);
    critic.backward(dq, wc, &g_critic, nullptr);
    critic_opt.step(critic.mutable_parameters(), g_critic);
    // actor: minimise -mean Q(s, pi(s)), dQ/da from the critic's action rows only
    actor.forward(S, wa);
    wc.prepare(critic, batch);
    wc.input().topRows(kObs) = S;
    wc.input().bottomRows(kAct) = wa.output();
    critic.forward(wc);
    critic.backward_input_rows(dq_actor.leftCols(batch), wc, kObs, kAct, &da, nullptr);
    actor.backward(da, wa, &g_actor, nullptr);
    actor_opt.step(actor.mutable_parameters(), g_actor);
    // targets, eqs. (32)-(33)
    soft_update(critic_target, critic, 0.005);
    soft_update(actor_target, actor, 0.005);
    // acting
    actor.infer(x, act, wa);
  }
};

TEST(NoAllocation, DdpgStepAfterWarmUp) {
  if (!AUVPLAN_ALLOC_COUNTING) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  DdpgStep step;
  step.run(DdpgStep::kBatch);
  step.run(DdpgStep::kBatch);
  const long before = allocations();
  for (int i = 0; i < 3; ++i) step.run(DdpgStep::kBatch);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(step.actor.parameters().allFinite());
  EXPECT_TRUE(step.critic.parameters().allFinite());
}

TEST(NoAllocation, SmallerBatchesReuseTheBuffers) {
  if (!AUVPLAN_ALLOC_COUNTING) GTEST_SKIP() << "allocation counting needs glibc and no sanitizer";
  DdpgStep step;
  step.run(DdpgStep::kBatch);
  // Each new batch size allocates its caller-side outputs once (and may change the GEMM
  // blocking); after that, the workspaces sized for 128 serve every smaller batch.
  for (int batch : {64, 1, 100}) step.run(batch);
  const long before = allocations();
  for (int batch : {64, 1, 100, DdpgStep::kBatch, 64}) step.run(batch);
  EXPECT_EQ(allocations() - before, 0);
}

}  // namespace
}  // namespace auvplan::nn
