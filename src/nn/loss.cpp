#include "auvplan/nn/loss.hpp"

#include "auvplan/core/error.hpp"

namespace auvplan::nn {

namespace {

template <class M>
double mse_impl(const Eigen::Ref<const M>& pred, const Eigen::Ref<const M>& target, M* grad) {
  using T = typename M::Scalar;
  AUVPLAN_CHECK(pred.rows() == target.rows() && pred.cols() == target.cols(),
                "mse_loss: pred is " << pred.rows() << " x " << pred.cols() << ", target "
                                     << target.rows() << " x " << target.cols());
  const double n = static_cast<double>(pred.size());
  AUVPLAN_CHECK(n > 0, "mse_loss: empty batch");
  double sum = 0.0;
  for (Eigen::Index j = 0; j < pred.cols(); ++j)
    sum += static_cast<double>((pred.col(j) - target.col(j)).squaredNorm());
  if (grad != nullptr) {
    // dL/dpred = 2 (pred - target) / N
    grad->resize(pred.rows(), pred.cols());
    grad->noalias() = static_cast<T>(2.0 / n) * (pred - target);
  }
  return sum / n;
}

}  // namespace

double mse_loss(const Eigen::Ref<const Eigen::MatrixXf>& pred,
                const Eigen::Ref<const Eigen::MatrixXf>& target, Eigen::MatrixXf* grad) {
  return mse_impl<Eigen::MatrixXf>(pred, target, grad);
}

double mse_loss(const Eigen::Ref<const Eigen::MatrixXd>& pred,
                const Eigen::Ref<const Eigen::MatrixXd>& target, Eigen::MatrixXd* grad) {
  return mse_impl<Eigen::MatrixXd>(pred, target, grad);
}

}  // namespace auvplan::nn
