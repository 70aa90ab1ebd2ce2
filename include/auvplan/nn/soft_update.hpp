#pragma once
// Polyak (soft) target-network update, eqs. (32)-(33) of the paper.

#include <Eigen/Core>

#include "auvplan/nn/mlp.hpp"

namespace auvplan::nn {

/// target <- rho * source + (1 - rho) * target, element-wise over flat parameter buffers
/// (eq. (32) for the critic w^Q', eq. (33) for the actor theta^pi'). rho in [0, 1]:
/// rho = 0 leaves target unchanged and rho = 1 copies source, both exactly (for finite
/// values). Aborts on a size mismatch. No allocation.
void soft_update(Eigen::Ref<Eigen::VectorXf> target,
                 const Eigen::Ref<const Eigen::VectorXf>& source, double rho);
void soft_update(Eigen::Ref<Eigen::VectorXd> target,
                 const Eigen::Ref<const Eigen::VectorXd>& source, double rho);

/// The same on two networks; aborts unless their specs match.
template <class T>
void soft_update(MlpT<T>& target, const MlpT<T>& source, double rho) {
  AUVPLAN_CHECK(target.spec() == source.spec(),
                "soft_update: target and source networks differ in shape");
  soft_update(target.mutable_parameters(), source.parameters(), rho);
}

}  // namespace auvplan::nn
