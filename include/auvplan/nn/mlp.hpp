#pragma once
// A dense multilayer perceptron with hand-written backpropagation, batched as columns so
// every layer is one GEMM. Parameters live in one flat buffer.

#include <Eigen/Core>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "auvplan/nn/mlp_spec.hpp"
#include "auvplan/nn/mlp_workspace.hpp"

namespace auvplan::nn {

/// Whether backward overwrites the gradient buffer or adds to it (to sum the gradients
/// of several losses or mini-batches without a temporary).
enum class GradMode { overwrite, accumulate };

namespace detail {
/// Shape and flat-buffer offsets of one layer (shared by MlpT<float> and MlpT<double>).
struct MlpLayer {
  int in = 0;
  int out = 0;
  Activation act = Activation::linear;
  Eigen::Index w_off = 0;  // W_l at flat[w_off, w_off + out * in), column-major
  Eigen::Index b_off = 0;  // b_l at flat[b_off, b_off + out)
};
}  // namespace detail

/// A multilayer perceptron y = f_L(W_L f_{L-1}(... f_1(W_1 x + b_1) ...) + b_L).
///
/// Layout. Layer l (1..L) maps width n_{l-1} to n_l with W_l (n_l x n_{l-1}, column-major)
/// and b_l (n_l). A batch is a matrix with one sample per COLUMN: X is input x B, Y is
/// output x B, so a layer is the single GEMM Z_l = W_l A_{l-1} + b_l 1^T.
/// All parameters are one contiguous vector, layer after layer, each layer W_l (column-
/// major) then b_l; W(l) and b(l) are Eigen::Map views into it. Gradients and optimiser
/// moments use the same layout (weight_view / bias_view map any such flat buffer), so
/// Adam, soft target updates and save/load are single vector operations.
///
/// T = float for training speed, double for gradient checks. A const network is safe to
/// share between threads, each with its own MlpWorkspaceT.
template <class T>
class MlpT {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "MlpT<float> or MlpT<double>");

 public:
  using Scalar = T;
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using MatMap = Eigen::Map<Mat>;
  using ConstMatMap = Eigen::Map<const Mat>;
  using VecMap = Eigen::Map<Vec>;
  using ConstVecMap = Eigen::Map<const Vec>;
  using Workspace = MlpWorkspaceT<T>;
  /// A flat gradient (or moment) buffer with num_parameters() entries in parameter layout.
  using Grad = Vec;

  /// An empty network (num_layers() == 0); assign a real one before use.
  MlpT() = default;

  /// Builds the layers of `spec` and initialises them from `rng` (see initialize()).
  /// Throws ConfigError listing every problem if validate(spec) is not empty.
  MlpT(const MlpSpec& spec, Rng& rng);

  /// Same, with a generator seeded by `seed`.
  MlpT(const MlpSpec& spec, std::uint64_t seed);

  /// Redraws all parameters as in DDPG (Lillicrap et al. 2016, Sec. 7): hidden layers
  /// W, b ~ U(-1/sqrt(fan_in), 1/sqrt(fan_in)); the last layer W, b ~ U(-v, v) with
  /// v = spec.final_layer_init. Values are drawn in double, in flat-buffer order, then
  /// rounded to T, so MlpT<float> and MlpT<double> from one seed agree to float rounding.
  void initialize(Rng& rng);

  /// The architecture this network was built from.
  const MlpSpec& spec() const noexcept { return spec_; }
  /// Number of affine layers L = hidden.size() + 1 (0 for a default-constructed network).
  int num_layers() const noexcept { return static_cast<int>(layers_.size()); }
  /// Rows of an input batch X and of an output batch Y.
  int input_size() const noexcept { return spec_.input; }
  int output_size() const noexcept { return spec_.output; }
  /// Input width n_{l-1} and output width n_l of layer l in [0, num_layers()).
  int layer_inputs(int l) const noexcept { return layers_[static_cast<std::size_t>(l)].in; }
  int layer_outputs(int l) const noexcept { return layers_[static_cast<std::size_t>(l)].out; }
  /// Activation of layer l.
  Activation layer_activation(int l) const noexcept {
    return layers_[static_cast<std::size_t>(l)].act;
  }
  /// Total number of weights and biases, sum over layers of n_l (n_{l-1} + 1).
  Eigen::Index num_parameters() const noexcept { return params_.size(); }

  /// The flat parameter vector (num_parameters()).
  const Vec& parameters() const noexcept { return params_; }
  /// Writable view of the flat parameters; its size is fixed.
  VecMap mutable_parameters() noexcept { return VecMap(params_.data(), params_.size()); }
  /// Replaces all parameters; aborts unless p.size() == num_parameters().
  void set_parameters(const Eigen::Ref<const Vec>& p);
  /// A zero gradient buffer (allocates).
  Grad zero_gradient() const { return Grad::Zero(params_.size()); }

  /// Views of layer l's W_l (n_l x n_{l-1}) and b_l (n_l) in the parameters.
  MatMap W(int l) noexcept { return weight_view(params_, l); }
  ConstMatMap W(int l) const noexcept { return weight_view(params_, l); }
  VecMap b(int l) noexcept { return bias_view(params_, l); }
  ConstVecMap b(int l) const noexcept { return bias_view(params_, l); }

  /// Views of layer l's weight / bias block in any flat buffer of num_parameters()
  /// entries (a gradient, an Adam moment).
  MatMap weight_view(Vec& flat, int l) const noexcept;
  ConstMatMap weight_view(const Vec& flat, int l) const noexcept;
  VecMap bias_view(Vec& flat, int l) const noexcept;
  ConstVecMap bias_view(const Vec& flat, int l) const noexcept;
  /// Offsets of W_l and b_l in the flat buffer.
  Eigen::Index weight_offset(int l) const noexcept {
    return layers_[static_cast<std::size_t>(l)].w_off;
  }
  Eigen::Index bias_offset(int l) const noexcept {
    return layers_[static_cast<std::size_t>(l)].b_off;
  }

  /// The same network in another scalar type (parameters rounded or widened).
  template <class U>
  MlpT<U> cast() const {
    MlpT<U> out;
    out.spec_ = spec_;
    out.layers_ = layers_;
    out.params_ = params_.template cast<U>();
    return out;
  }

  /// Batched forward pass on X (input x B, B >= 1): copies X into ws.input(), then runs
  /// forward(ws). The output is ws.output() (output x B). Allocates only when ws has to
  /// grow (first call, larger batch).
  void forward(const Eigen::Ref<const Mat>& X, Workspace& ws) const;

  /// Forward pass on the input already written into ws.input() after ws.prepare(*this, B).
  /// Caches every post-activation A_l in ws for backward. Never allocates.
  void forward(Workspace& ws) const;

  /// Backpropagates dY = dL/dY (output x B, the batch of the last forward on ws).
  ///  - param_grad (num_parameters()): receives dL/dtheta, overwritten or accumulated per
  ///    `mode`; nullptr skips every weight and bias gradient (no dW GEMMs), e.g. to take
  ///    dQ/da through a critic without touching its gradients.
  ///  - input_grad: receives dL/dX (input x B), resized if needed; nullptr skips the
  ///    first layer's input-gradient GEMM. Always overwritten (never accumulated).
  /// Never allocates when input_grad already has the right size.
  void backward(const Eigen::Ref<const Mat>& dY, Workspace& ws, Grad* param_grad, Mat* input_grad,
                GradMode mode = GradMode::overwrite) const;

  /// Like backward, but returns the input gradient only for the input rows
  /// [row_begin, row_begin + row_count): dX_slice = W_1[:, slice]^T dZ_1 (row_count x B),
  /// without forming the full dL/dX. This is dQ/da for a critic fed [s; a].
  /// input_rows_grad is required (resized if needed); param_grad as in backward.
  void backward_input_rows(const Eigen::Ref<const Mat>& dY, Workspace& ws, Eigen::Index row_begin,
                           Eigen::Index row_count, Mat* input_rows_grad, Grad* param_grad = nullptr,
                           GradMode mode = GradMode::overwrite) const;

  /// Single-sample evaluation y = f(x) (x: input, y: output) by matrix-vector products,
  /// caching nothing (the forward cache in ws is left intact). Allocates only on the
  /// first use of ws with this network's shape.
  void infer(const Eigen::Ref<const Vec>& x, Eigen::Ref<Vec> y, Workspace& ws) const;

  /// Convenience single-sample evaluation that allocates its result and scratch.
  Vec infer(const Eigen::Ref<const Vec>& x) const;

  /// Writes the spec and the parameters in the binary layout of docs (mlp_io.cpp):
  /// magic "AUVNNMLP", u32 version 1, u32 scalar bytes, i32 input, i32 output,
  /// u32 hidden count, i32 hidden widths, u8 hidden_act, u8 output_act,
  /// f64 final_layer_init, u64 parameter count, raw parameters; all little-endian.
  void save(ByteWriter& out) const;

  /// Reads what save() wrote. A file written with the other scalar type is converted
  /// (bit-exact only for the same type). Throws IoError on a bad magic, version, spec,
  /// parameter count or truncated data.
  static MlpT load(ByteReader& in);

 private:
  template <class U>
  friend class MlpT;

  void build(const MlpSpec& spec);
  void backward_impl(const Eigen::Ref<const Mat>& dY, Workspace& ws, Grad* param_grad,
                     GradMode mode, Mat* input_grad, Eigen::Index row_begin,
                     Eigen::Index row_count) const;

  MlpSpec spec_;
  std::vector<detail::MlpLayer> layers_;
  Vec params_;
};

using Mlp = MlpT<float>;
using MlpD = MlpT<double>;
using MlpWorkspace = MlpWorkspaceT<float>;
using MlpWorkspaceD = MlpWorkspaceT<double>;

extern template class MlpT<float>;
extern template class MlpT<double>;
extern template class MlpWorkspaceT<float>;
extern template class MlpWorkspaceT<double>;

}  // namespace auvplan::nn
