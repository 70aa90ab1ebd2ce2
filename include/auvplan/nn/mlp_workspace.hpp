#pragma once
// Preallocated scratch for MlpT::forward / backward / infer.

#include <Eigen/Core>
#include <vector>

namespace auvplan::nn {

template <class T>
class MlpT;

/// Everything a forward/backward pass of one MlpT<T> writes: the cached post-activations
/// A_0 = X, A_1, ..., A_L (each width_l x batch, column-major, one sample per column), two
/// ping-pong gradient buffers, the GEMM packing arena and two vectors for `infer`.
///
/// Buffers are sized for a capacity (the largest batch seen so far) and only reallocated
/// when a larger batch or a network of another shape arrives, so a training loop with a
/// fixed batch does no heap allocation after its first step. One workspace can serve
/// several networks of the same shape (critic and target critic), but each forward
/// overwrites the cache that the following backward reads.
///
/// Not thread-safe: give each thread its own workspace (networks are shared read-only).
template <class T>
class MlpWorkspaceT {
 public:
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using MatMap = Eigen::Map<Mat>;
  using ConstMatMap = Eigen::Map<const Mat>;

  MlpWorkspaceT() = default;

  /// Sizes the workspace for `net` and batches up to `max_batch` (>= 1). Allocates.
  MlpWorkspaceT(const MlpT<T>& net, Eigen::Index max_batch) { prepare(net, max_batch); }

  /// Makes the workspace fit `net` at `batch` columns (>= 1) and sets the current batch.
  /// Allocates only if the network's layer widths differ from the last ones or `batch`
  /// exceeds the capacity; otherwise it only records the batch. Invalidates the cache.
  void prepare(const MlpT<T>& net, Eigen::Index batch);

  /// The current batch size (columns of input() and output()).
  Eigen::Index batch() const noexcept { return batch_; }
  /// The largest batch the buffers hold without reallocation.
  Eigen::Index capacity() const noexcept { return capacity_; }

  /// Input block A_0, input x batch. Fill it after prepare() and call MlpT::forward(ws)
  /// to run without copying the input (e.g. to assemble [state; action] for a critic).
  MatMap input() noexcept { return layer_map(0); }

  /// Network output A_L, output x batch, valid after forward.
  ConstMatMap output() const noexcept { return activation(static_cast<int>(width_.size()) - 1); }

  /// Cached post-activation A_l (width_l x batch); l = 0 is the input, l = L the output.
  ConstMatMap activation(int l) const noexcept {
    return ConstMatMap(act_[static_cast<std::size_t>(l)].data(),
                       width_[static_cast<std::size_t>(l)], batch_);
  }

  /// True after a forward pass on the current batch (backward requires it).
  bool has_forward() const noexcept { return has_forward_; }

 private:
  friend class MlpT<T>;

  MatMap layer_map(int l) noexcept {
    return MatMap(act_[static_cast<std::size_t>(l)].data(), width_[static_cast<std::size_t>(l)],
                  batch_);
  }

  std::vector<Eigen::Index> width_;  // width_[l] of A_l, l = 0..L
  std::vector<Vec> act_;             // act_[l]: width_[l] * capacity_ entries
  Vec grad_[2];                      // max hidden/output width * capacity_ each
  Vec pack_a_, pack_b_, pack_t_;     // GEMM packing arena and transposed-result scratch
  Vec infer_[2];                     // max width each, for infer()
  Eigen::Index batch_ = 0;
  Eigen::Index capacity_ = 0;
  bool has_forward_ = false;
};

}  // namespace auvplan::nn
