#pragma once
// Shared helpers of the DDPG tests: small configs, random batches, byte comparison.

#include <Eigen/Core>
#include <cstring>

#include "auvplan/core/rng.hpp"
#include "auvplan/rl/ddpg_params.hpp"
#include "auvplan/rl/replay_buffer.hpp"

// This namespace shadows auvplan::test inside auvplan::rl; the using-directive keeps the
// shared support (test::tol, test::AllocationCounter, ...) reachable as test:: from there,
// also when the module's test files are compiled as one unity translation unit.
namespace auvplan::test {}
namespace auvplan::rl::test {
using namespace auvplan::test;

/// A small, fast configuration: one gradient step per env step, no warmup.
inline DdpgParams small_params(std::uint64_t seed = 7) {
  DdpgParams p;
  p.actor_hidden = {16, 12};
  p.critic_hidden = {16, 12};
  p.batch_size = 8;
  p.replay_capacity = 5000;
  p.warmup_episodes = 0;
  p.warmup_steps = 0;
  p.update_every = 1;
  p.gradient_steps = 1;
  p.final_layer_init = 0.3;  // outputs of order 0.1, so gradients are far from zero
  p.seed = seed;
  return p;
}

/// B transitions with observations ~ U(-2, 2), actions ~ U(low, high), rewards ~ U(-1, 1)
/// and done = 1 with probability done_fraction.
inline Batch random_batch(int obs, const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                          Eigen::Index b, Rng& rng, double done_fraction = 0.3) {
  Batch batch;
  const auto act = static_cast<int>(low.size());
  batch.resize(obs, act, b);
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int i = 0; i < obs; ++i) {
      batch.obs(i, j) = static_cast<float>(rng.uniform(-2.0, 2.0));
      batch.next_obs(i, j) = static_cast<float>(rng.uniform(-2.0, 2.0));
    }
    for (int i = 0; i < act; ++i)
      batch.action(i, j) = static_cast<float>(rng.uniform(low[i], high[i]));
    batch.reward(0, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
    batch.done(0, j) = rng.uniform() < done_fraction ? 1.0f : 0.0f;
    batch.index(0, j) = j;
  }
  return batch;
}

/// Bit-for-bit equality of two dense Eigen objects of the same shape.
template <class A, class B>
bool same_bits(const Eigen::DenseBase<A>& a, const Eigen::DenseBase<B>& b) {
  using S = typename A::Scalar;
  static_assert(std::is_same_v<S, typename B::Scalar>);
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> x = a, y = b;
  return std::memcmp(x.data(), y.data(), static_cast<std::size_t>(x.size()) * sizeof(S)) == 0;
}

}  // namespace auvplan::rl::test
