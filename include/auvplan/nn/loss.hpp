#pragma once
// Losses with their gradients, in the batch-as-columns layout of MlpT.

#include <Eigen/Core>

namespace auvplan::nn {

/// Mean squared error L = (1/N) sum_ij (pred_ij - target_ij)^2 over all N = rows * cols
/// entries (eq. (25); with one output row it is the critic loss, and dL/dpred is eq. (27)'s
/// -(2/N)(y - Q)). Writes dL/dpred = 2 (pred - target) / N into grad (resized if needed;
/// nullptr skips it). pred and target have the same shape. Returns L in double.
double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& pred,
                const Eigen::Ref<const Eigen::MatrixXf>& target, Eigen::MatrixXf* grad);
double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& pred,
                const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd* grad);

}  // namespace auvplan::nn
