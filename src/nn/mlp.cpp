// gemm.hpp first: it brings in Eigen with a diagnostic guard (see there).
// clang-format off
#include "nn/gemm.hpp"
#include "auvplan/nn/mlp.hpp"
// clang-format on

#include <algorithm>
#include <cmath>
#include <string>

#include "auvplan/core/error.hpp"

namespace auvplan::nn {

namespace {

using Eigen::Index;

// a <- f(a) over n contiguous entries. ReLU is written so that NaN propagates instead of
// being clamped to 0: numerical trouble must surface at the end of the step.
template <class T>
void activate(Activation act, T* a, Index n) noexcept {
  switch (act) {
    case Activation::relu:
      for (Index i = 0; i < n; ++i) a[i] = a[i] < T(0) ? T(0) : a[i];
      break;
    case Activation::tanh: {
      Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> v(a, n);
      v = v.tanh();
      break;
    }
    case Activation::linear:
      break;
  }
}

// g <- g .* f'(z) over a rows x cols block (contiguous, ld = rows), with f'(z) written
// through the cached output a = f(z): relu' = [a > 0], tanh' = 1 - a^2, linear' = 1.
// If db is given, also db += g 1 (the bias gradient) in the same pass over g.
template <class T>
void backprop_activation(Activation act, const T* a, T* g, Index rows, Index cols, T* db) noexcept {
  for (Index j = 0; j < cols; ++j) {
    const T* aj = a + j * rows;
    T* gj = g + j * rows;
    switch (act) {
      case Activation::relu:
        for (Index i = 0; i < rows; ++i) gj[i] = aj[i] > T(0) ? gj[i] : T(0);
        break;
      case Activation::tanh:
        for (Index i = 0; i < rows; ++i) gj[i] *= T(1) - aj[i] * aj[i];
        break;
      case Activation::linear:
        break;
    }
    if (db != nullptr)
      for (Index i = 0; i < rows; ++i) db[i] += gj[i];
  }
}

// db += dZ 1 (row sums of a rows x cols block with leading dimension ld), one column at a
// time so every update is a contiguous vector add.
template <class T>
void add_row_sums(const T* dz, Index rows, Index cols, Index ld, T* db) noexcept {
  Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, 1>> acc(db, rows);
  for (Index j = 0; j < cols; ++j)
    acc += Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>(dz + j * ld, rows);
}

std::string join_issues(const Issues& issues) {
  std::string out;
  for (const Issue& issue : issues) {
    if (!out.empty()) out += "; ";
    out += issue.path + ": " + issue.message;
  }
  return out;
}

}  // namespace

// ---- workspace -------------------------------------------------------------------------

template <class T>
void MlpWorkspaceT<T>::prepare(const MlpT<T>& net, Index batch) {
  AUVPLAN_CHECK(batch >= 1, "MlpWorkspace::prepare: batch must be >= 1, got " << batch);
  AUVPLAN_CHECK(net.num_layers() >= 1, "MlpWorkspace::prepare: the network is empty");
  const std::size_t n_act = static_cast<std::size_t>(net.num_layers()) + 1;
  bool same_shape = width_.size() == n_act && width_[0] == net.input_size();
  for (int l = 0; same_shape && l < net.num_layers(); ++l)
    same_shape = width_[static_cast<std::size_t>(l) + 1] == net.layer_outputs(l);
  // Grow (never shrink) so that alternating batch sizes settle without reallocation.
  if (!same_shape || batch > capacity_) {
    const Index cap = same_shape ? std::max(batch, capacity_) : batch;
    width_.assign(n_act, 0);
    width_[0] = net.input_size();
    Index max_out = 1;
    for (int l = 0; l < net.num_layers(); ++l) {
      width_[static_cast<std::size_t>(l) + 1] = net.layer_outputs(l);
      max_out = std::max<Index>(max_out, net.layer_outputs(l));
    }
    act_.resize(n_act);
    for (std::size_t l = 0; l < n_act; ++l) act_[l].resize(width_[l] * cap);
    grad_[0].resize(max_out * cap);
    grad_[1].resize(max_out * cap);
    infer_[0].resize(max_out);
    infer_[1].resize(max_out);
    capacity_ = cap;
  }
  batch_ = batch;
  has_forward_ = false;
}

// ---- construction and parameters -------------------------------------------------------

template <class T>
MlpT<T>::MlpT(const MlpSpec& spec, Rng& rng) {
  build(spec);
  initialize(rng);
}

template <class T>
MlpT<T>::MlpT(const MlpSpec& spec, std::uint64_t seed) {
  build(spec);
  Rng rng(seed);
  initialize(rng);
}

template <class T>
void MlpT<T>::build(const MlpSpec& spec) {
  const Issues issues = validate(spec);
  if (!issues.empty()) throw ConfigError("invalid MlpSpec: " + join_issues(issues));
  spec_ = spec;
  layers_.clear();
  Index offset = 0;
  int in = spec.input;
  const std::size_t n_layers = spec.hidden.size() + 1;
  for (std::size_t l = 0; l < n_layers; ++l) {
    const bool last = l + 1 == n_layers;
    detail::MlpLayer layer;
    layer.in = in;
    layer.out = last ? spec.output : spec.hidden[l];
    layer.act = last ? spec.output_act : spec.hidden_act;
    layer.w_off = offset;
    layer.b_off = offset + Index(layer.out) * layer.in;
    offset = layer.b_off + layer.out;
    layers_.push_back(layer);
    in = layer.out;
  }
  params_ = Vec::Zero(offset);
}

template <class T>
void MlpT<T>::initialize(Rng& rng) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const detail::MlpLayer& layer = layers_[l];
    const bool last = l + 1 == layers_.size();
    // Fan-in scaling keeps hidden pre-activations O(1); the small final range keeps the
    // initial policy and Q outputs near zero (Lillicrap et al. 2016, Sec. 7).
    const double bound =
        last ? spec_.final_layer_init : 1.0 / std::sqrt(static_cast<double>(layer.in));
    for (Index i = layer.w_off; i < layer.b_off + layer.out; ++i)
      params_[i] = static_cast<T>(rng.uniform(-bound, bound));
  }
}

template <class T>
void MlpT<T>::set_parameters(const Eigen::Ref<const Vec>& p) {
  AUVPLAN_CHECK(p.size() == params_.size(),
                "MlpT::set_parameters: expected " << params_.size() << " values, got " << p.size());
  params_ = p;
}

template <class T>
typename MlpT<T>::MatMap MlpT<T>::weight_view(Vec& flat, int l) const noexcept {
  const detail::MlpLayer& layer = layers_[static_cast<std::size_t>(l)];
  return MatMap(flat.data() + layer.w_off, layer.out, layer.in);
}

template <class T>
typename MlpT<T>::ConstMatMap MlpT<T>::weight_view(const Vec& flat, int l) const noexcept {
  const detail::MlpLayer& layer = layers_[static_cast<std::size_t>(l)];
  return ConstMatMap(flat.data() + layer.w_off, layer.out, layer.in);
}

template <class T>
typename MlpT<T>::VecMap MlpT<T>::bias_view(Vec& flat, int l) const noexcept {
  const detail::MlpLayer& layer = layers_[static_cast<std::size_t>(l)];
  return VecMap(flat.data() + layer.b_off, layer.out);
}

template <class T>
typename MlpT<T>::ConstVecMap MlpT<T>::bias_view(const Vec& flat, int l) const noexcept {
  const detail::MlpLayer& layer = layers_[static_cast<std::size_t>(l)];
  return ConstVecMap(flat.data() + layer.b_off, layer.out);
}

// ---- forward ---------------------------------------------------------------------------

template <class T>
void MlpT<T>::forward(const Eigen::Ref<const Mat>& X, Workspace& ws) const {
  AUVPLAN_CHECK(X.rows() == spec_.input,
                "MlpT::forward: input must have " << spec_.input << " rows, got " << X.rows());
  ws.prepare(*this, X.cols());
  MatMap in = ws.input();
  if (in.data() != X.data()) in = X;
  forward(ws);
}

template <class T>
void MlpT<T>::forward(Workspace& ws) const {
  AUVPLAN_CHECK(!layers_.empty(), "MlpT::forward: the network is empty");
  AUVPLAN_CHECK(
      ws.width_.size() == layers_.size() + 1 && ws.width_[0] == spec_.input && ws.batch_ >= 1,
      "MlpT::forward: workspace not prepared for this network (call ws.prepare(net, batch))");
  const Index B = ws.batch_;
  detail::GemmArena<T> arena{ws.pack_a_, ws.pack_b_, ws.pack_t_};
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const detail::MlpLayer& layer = layers_[l];
    AUVPLAN_CHECK(ws.width_[l + 1] == layer.out,
                  "MlpT::forward: workspace shaped for another network");
    const T* a_prev = ws.act_[l].data();
    T* z = ws.act_[l + 1].data();
    // Z_l = b_l 1^T + W_l A_{l-1}: seed every column with the bias, then let the GEMM
    // accumulate onto it (the product would zero-fill the output anyway).
    const ConstVecMap bias(params_.data() + layer.b_off, layer.out);
    for (Index j = 0; j < B; ++j) VecMap(z + j * layer.out, layer.out) = bias;
    const detail::GemmOperand<T> W_op{params_.data() + layer.w_off, layer.out, layer.in, layer.out};
    const detail::GemmOperand<T> A_op{a_prev, layer.in, B, layer.in};
    detail::gemm(W_op, A_op, z, layer.out, T(1), true, arena);
    // A_l = f_l(Z_l), cached for backward.
    activate(layer.act, z, Index(layer.out) * B);
  }
  ws.has_forward_ = true;
}

// ---- backward --------------------------------------------------------------------------

template <class T>
void MlpT<T>::backward(const Eigen::Ref<const Mat>& dY, Workspace& ws, Grad* param_grad,
                       Mat* input_grad, GradMode mode) const {
  backward_impl(dY, ws, param_grad, mode, input_grad, 0, spec_.input);
}

template <class T>
void MlpT<T>::backward_input_rows(const Eigen::Ref<const Mat>& dY, Workspace& ws, Index row_begin,
                                  Index row_count, Mat* input_rows_grad, Grad* param_grad,
                                  GradMode mode) const {
  AUVPLAN_CHECK(input_rows_grad != nullptr,
                "MlpT::backward_input_rows: input_rows_grad is required");
  AUVPLAN_CHECK(row_begin >= 0 && row_count >= 1 && row_begin + row_count <= spec_.input,
                "MlpT::backward_input_rows: rows [" << row_begin << ", " << row_begin + row_count
                                                    << ") outside the input [0, " << spec_.input
                                                    << ")");
  backward_impl(dY, ws, param_grad, mode, input_rows_grad, row_begin, row_count);
}

template <class T>
void MlpT<T>::backward_impl(const Eigen::Ref<const Mat>& dY, Workspace& ws, Grad* param_grad,
                            GradMode mode, Mat* input_grad, Index row_begin,
                            Index row_count) const {
  AUVPLAN_CHECK(
      ws.has_forward_ && ws.width_.size() == layers_.size() + 1 && ws.width_[0] == spec_.input,
      "MlpT::backward: workspace holds no forward pass of this network");
  const Index B = ws.batch_;
  AUVPLAN_CHECK(dY.rows() == spec_.output && dY.cols() == B,
                "MlpT::backward: dY must be " << spec_.output << " x " << B << ", got " << dY.rows()
                                              << " x " << dY.cols());
  if (param_grad != nullptr)
    AUVPLAN_CHECK(param_grad->size() == params_.size(), "MlpT::backward: param_grad must have "
                                                            << params_.size() << " entries, got "
                                                            << param_grad->size());
  const bool accumulate = mode == GradMode::accumulate;
  detail::GemmArena<T> arena{ws.pack_a_, ws.pack_b_, ws.pack_t_};

  // Notation: A_l = f_l(Z_l), Z_l = W_l A_{l-1} + b_l 1^T, G_l = dL/dA_l, dZ_l = dL/dZ_l.
  // The bias gradient db_l = dZ_l 1 is summed in the same pass that forms dZ_l.
  auto bias_grad = [&](const detail::MlpLayer& layer) -> T* {
    if (param_grad == nullptr) return nullptr;
    T* db = param_grad->data() + layer.b_off;
    if (!accumulate) VecMap(db, layer.out).setZero();
    return db;
  };

  // dZ_L = G_L .* f_L'(Z_L) with G_L = dY. A linear output reads dY in place.
  const int L = num_layers();
  const detail::MlpLayer& top = layers_.back();
  const T* dz = dY.data();
  Index ld_dz = dY.outerStride();
  int cur = -1;  // which ws.grad_ buffer holds dz (-1: the caller's dY)
  if (top.act != Activation::linear) {
    T* g = ws.grad_[0].data();
    for (Index j = 0; j < B; ++j) VecMap(g + j * top.out, top.out) = dY.col(j);
    backprop_activation(top.act, ws.act_[static_cast<std::size_t>(L)].data(), g, top.out, B,
                        bias_grad(top));
    dz = g;
    ld_dz = top.out;
    cur = 0;
  } else if (param_grad != nullptr) {
    add_row_sums(dz, top.out, B, ld_dz, bias_grad(top));
  }

  for (int l = L - 1; l >= 0; --l) {
    const detail::MlpLayer& layer = layers_[static_cast<std::size_t>(l)];
    const T* a_prev = ws.act_[static_cast<std::size_t>(l)].data();
    const detail::GemmOperand<T> dZ_op{dz, layer.out, B, ld_dz};
    if (param_grad != nullptr) {
      // dW_l = dZ_l A_{l-1}^T   (n_l x B)(B x n_{l-1})
      const detail::GemmOperand<T> At_op{a_prev, layer.in, B, layer.in, true};
      detail::gemm(dZ_op, At_op, param_grad->data() + layer.w_off, layer.out, T(1), accumulate,
                   arena);
    }
    const detail::GemmOperand<T> Wt_op{params_.data() + layer.w_off, layer.out, layer.in, layer.out,
                                       true};
    if (l > 0) {
      // G_{l-1} = W_l^T dZ_l    (n_{l-1} x n_l)(n_l x B), into the buffer dz does not use
      const int next = cur == 0 ? 1 : 0;
      T* g = ws.grad_[next].data();
      detail::gemm(Wt_op, dZ_op, g, layer.in, T(1), false, arena);
      // dZ_{l-1} = G_{l-1} .* f_{l-1}'(Z_{l-1}) in place; db_{l-1} = dZ_{l-1} 1
      const detail::MlpLayer& below = layers_[static_cast<std::size_t>(l) - 1];
      backprop_activation(below.act, a_prev, g, layer.in, B, bias_grad(below));
      dz = g;
      ld_dz = layer.in;
      cur = next;
    } else if (input_grad != nullptr) {
      // dX[r0:r0+n] = W_1[:, r0:r0+n]^T dZ_1   (n x n_1)(n_1 x B); the slice is contiguous
      // columns of W_1, so only the requested rows are computed.
      input_grad->resize(row_count, B);
      const detail::GemmOperand<T> Ws_op{params_.data() + layer.w_off + row_begin * layer.out,
                                         layer.out, row_count, layer.out, true};
      detail::gemm(Ws_op, dZ_op, input_grad->data(), row_count, T(1), false, arena);
    }
  }
}

// ---- single-sample inference -----------------------------------------------------------

template <class T>
void MlpT<T>::infer(const Eigen::Ref<const Vec>& x, Eigen::Ref<Vec> y, Workspace& ws) const {
  AUVPLAN_CHECK(!layers_.empty(), "MlpT::infer: the network is empty");
  AUVPLAN_CHECK(x.size() == spec_.input && y.size() == spec_.output,
                "MlpT::infer: expected x of " << spec_.input << " and y of " << spec_.output
                                              << ", got " << x.size() << " and " << y.size());
  Index max_out = 1;
  for (const detail::MlpLayer& layer : layers_) max_out = std::max<Index>(max_out, layer.out);
  if (ws.infer_[0].size() < max_out) {
    ws.infer_[0].resize(max_out);
    ws.infer_[1].resize(max_out);
  }
  const T* in = x.data();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const detail::MlpLayer& layer = layers_[l];
    T* out = l + 1 == layers_.size() ? y.data() : ws.infer_[l % 2].data();
    // h_l = f_l(W_l h_{l-1} + b_l), a matrix-vector product per layer
    VecMap h(out, layer.out);
    h = ConstVecMap(params_.data() + layer.b_off, layer.out);
    h.noalias() +=
        ConstMatMap(params_.data() + layer.w_off, layer.out, layer.in) * ConstVecMap(in, layer.in);
    activate(layer.act, out, layer.out);
    in = out;
  }
}

template <class T>
typename MlpT<T>::Vec MlpT<T>::infer(const Eigen::Ref<const Vec>& x) const {
  Workspace ws;
  Vec y(spec_.output);
  infer(x, y, ws);
  return y;
}

template class MlpT<float>;
template class MlpT<double>;
template class MlpWorkspaceT<float>;
template class MlpWorkspaceT<double>;

}  // namespace auvplan::nn
