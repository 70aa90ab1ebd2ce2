// No heap allocation in forward / backward / Adam / soft update / infer after warm-up.
//
// Counted with tests/support/alloc_counter.hpp, which sees Eigen's aligned_malloc (its GEMM
// packing buffers are exactly what we need to catch) as well as operator new.

#include <gtest/gtest.h>

#include <map>

#include "auvplan/nn/adam.hpp"
#include "auvplan/nn/loss.hpp"
#include "auvplan/nn/mlp.hpp"
#include "auvplan/nn/soft_update.hpp"
#include "nn/nn_test_util.hpp"
#include "support/alloc_counter.hpp"

namespace auvplan::nn {
namespace {

using Eigen::MatrixXf;
using Eigen::VectorXf;

MlpSpec spec_of(int in, int out, Activation act_out) {
  MlpSpec spec;
  spec.input = in;
  spec.hidden = {256, 256};
  spec.output = out;
  spec.output_act = act_out;
  return spec;
}

TEST(NoAllocation, CounterSeesEigenAndOperatorNew) {
  if (!auvplan::test::kCountsAllocations) GTEST_SKIP() << auvplan::test::kNoAllocationCounting;
  auvplan::test::AllocationCounter counter;
  VectorXf v(100000);
  v.setOnes();
  EXPECT_GT(counter.count(), 0u);
  const std::size_t mid = counter.count();
  auto* p = new int(3);
  EXPECT_GT(counter.count(), mid);
  delete p;
  // An Eigen product into fresh storage at the DDPG shape allocates (packing buffers),
  // which is why MlpT routes its products through a preallocated arena.
  const MatrixXf W = MatrixXf::Ones(256, 256), X = MatrixXf::Ones(256, 128);
  MatrixXf Y(256, 128);
  const std::size_t pre = counter.count();
  Y.noalias() = W * X;
  EXPECT_GT(counter.count(), pre);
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

TEST(NoAllocation, DdpgStepAfterWarmUpDoesNotAllocate) {
  if (!auvplan::test::kCountsAllocations) GTEST_SKIP() << auvplan::test::kNoAllocationCounting;
  DdpgStep step;
  step.run(DdpgStep::kBatch);
  step.run(DdpgStep::kBatch);
  auvplan::test::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) step.run(DdpgStep::kBatch);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(step.actor.parameters().allFinite());
  EXPECT_TRUE(step.critic.parameters().allFinite());
}

TEST(NoAllocation, SmallerBatchesAfterWarmUpDoNotAllocate) {
  if (!auvplan::test::kCountsAllocations) GTEST_SKIP() << auvplan::test::kNoAllocationCounting;
  DdpgStep step;
  step.run(DdpgStep::kBatch);
  // Each new batch size allocates its caller-side outputs once (and may change the GEMM
  // blocking); after that, the workspaces sized for 128 serve every smaller batch.
  for (int batch : {64, 1, 100}) step.run(batch);
  auvplan::test::AllocationCounter counter;
  for (int batch : {64, 1, 100, DdpgStep::kBatch, 64}) step.run(batch);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace auvplan::nn
