#pragma once
// Allocation-free GEMM on top of Eigen's blocked kernel (private to the nn module).
//
// Why not `C.noalias() = A * B`: Eigen's product wrapper builds a blocking object per call
// and heap-allocates its packing buffers whenever they exceed EIGEN_STACK_ALLOCATION_LIMIT
// (128 KiB), which a 256 x 256 float layer already does. Here the packing buffers come from
// an arena owned by the caller's workspace, grown only when a larger shape first appears.
// The kernel itself (gebp, packing, cache blocking) is Eigen's, reached through
// Eigen::internal::general_matrix_matrix_product, whose signature is the Eigen 3.4 one.
// Thin shapes are routed to faster paths: a vector operand to Eigen's GEMV, and a result
// with few rows (the 1- or 4-wide output layers) is computed transposed, because the
// kernel's register panel spans rows (mr = 48 floats with AVX-512) and would sit mostly idle.

#include <algorithm>

// GCC 12 with -fsanitize=address reports the _mm512_undefined_ps() inside its own AVX-512
// header as -Wuninitialized once Eigen's packing transposes are inlined here. GCC keys
// diagnostics to the header's location, so this silences only that header, and only when
// this file is the first to bring in Eigen (mlp.cpp includes it first for that reason).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <Eigen/Core>
#pragma GCC diagnostic pop
#else
#include <Eigen/Core>
#endif

// The internal entry points below have this signature in Eigen 3.4 only; a newer Eigen
// must be checked (and this assertion moved) before the build may proceed.
static_assert(
    EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION == 4,
    "nn/gemm.hpp calls Eigen 3.4 internals (general_matrix_matrix_product, level3_blocking)");

namespace auvplan::nn::detail {

/// Packing buffers and transposed-result scratch for gemm(); grown on demand.
template <class T>
struct GemmArena {
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  Vec& a;
  Vec& b;
  Vec& t;
};

/// A dense operand: rows x cols of the stored column-major matrix with leading dimension
/// ld; `trans` means the operand is its transpose (cols x rows).
template <class T>
struct GemmOperand {
  const T* data;
  Eigen::Index rows;
  Eigen::Index cols;
  Eigen::Index ld;
  bool trans = false;

  Eigen::Index op_rows() const noexcept { return trans ? cols : rows; }
  Eigen::Index op_cols() const noexcept { return trans ? rows : cols; }
  GemmOperand transposed() const noexcept { return {data, rows, cols, ld, !trans}; }
};

template <class T>
class ArenaBlocking : public Eigen::internal::level3_blocking<T, T> {
 public:
  // Eigen's own cache-size heuristic picks kc, mc, nc; the arena only provides the memory.
  ArenaBlocking(Eigen::Index m, Eigen::Index n, Eigen::Index k, GemmArena<T>& arena) {
    this->m_mc = m;
    this->m_nc = n;
    this->m_kc = k;
    Eigen::internal::computeProductBlockingSizes<T, T, 1>(this->m_kc, this->m_mc, this->m_nc,
                                                          Eigen::Index(1));
    // Sizes as general_matrix_matrix_product::run computes them (kc*mc, kc*nc).
    const Eigen::Index size_a = this->m_kc * std::min(m, this->m_mc);
    const Eigen::Index size_b = this->m_kc * std::min(n, this->m_nc);
    if (arena.a.size() < size_a) arena.a.resize(size_a);
    if (arena.b.size() < size_b) arena.b.resize(size_b);
    this->m_blockA = arena.a.data();
    this->m_blockB = arena.b.data();
  }
};

template <class T, int OrderA, int OrderB>
inline void gebp_run(Eigen::Index m, Eigen::Index n, Eigen::Index k, const T* a, Eigen::Index lda,
                     const T* b, Eigen::Index ldb, T* c, Eigen::Index ldc, T alpha,
                     GemmArena<T>& arena) {
  ArenaBlocking<T> blocking(m, n, k, arena);
  Eigen::internal::general_matrix_matrix_product<Eigen::Index, T, OrderA, false, T, OrderB, false,
                                                 Eigen::ColMajor, 1>::run(m, n, k, a, lda, b, ldb,
                                                                          c, 1, ldc, alpha,
                                                                          blocking);
}

/// C += alpha op(A) op(B) through the blocked kernel; C is m x n column-major with ldc.
template <class T>
inline void gebp_acc(const GemmOperand<T>& A, const GemmOperand<T>& B, T* c, Eigen::Index ldc,
                     T alpha, GemmArena<T>& arena) {
  const Eigen::Index m = A.op_rows(), n = B.op_cols(), k = A.op_cols();
  // A stored column-major and read transposed is a row-major m x k operand with the same ld.
  if (!A.trans && !B.trans)
    gebp_run<T, Eigen::ColMajor, Eigen::ColMajor>(m, n, k, A.data, A.ld, B.data, B.ld, c, ldc,
                                                  alpha, arena);
  else if (!A.trans && B.trans)
    gebp_run<T, Eigen::ColMajor, Eigen::RowMajor>(m, n, k, A.data, A.ld, B.data, B.ld, c, ldc,
                                                  alpha, arena);
  else if (A.trans && !B.trans)
    gebp_run<T, Eigen::RowMajor, Eigen::ColMajor>(m, n, k, A.data, A.ld, B.data, B.ld, c, ldc,
                                                  alpha, arena);
  else
    gebp_run<T, Eigen::RowMajor, Eigen::RowMajor>(m, n, k, A.data, A.ld, B.data, B.ld, c, ldc,
                                                  alpha, arena);
}

/// Results with at most this many rows (and more columns) are computed transposed.
inline constexpr Eigen::Index kThinResultRows = 16;

/// C = alpha op(A) op(B) (accumulate = false) or C += alpha op(A) op(B) (accumulate = true).
/// C is m x n column-major with leading dimension ldc; op(A) is m x k, op(B) is k x n.
/// No heap allocation once the arena has seen the shape.
template <class T>
void gemm(const GemmOperand<T>& A, const GemmOperand<T>& B, T* c, Eigen::Index ldc, T alpha,
          bool accumulate, GemmArena<T>& arena) {
  using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using Strided = Eigen::Map<const Mat, 0, Eigen::OuterStride<>>;
  using StridedOut = Eigen::Map<Mat, 0, Eigen::OuterStride<>>;
  using VecIn = Eigen::Map<const Vec, 0, Eigen::InnerStride<>>;
  using VecOut = Eigen::Map<Vec, 0, Eigen::InnerStride<>>;
  const Eigen::Index m = A.op_rows(), n = B.op_cols(), k = A.op_cols();
  if (m == 0 || n == 0) return;
  StridedOut C(c, m, n, Eigen::OuterStride<>(ldc));
  if (k == 0) {
    if (!accumulate) C.setZero();
    return;
  }

  // Matrix-vector shapes: Eigen's GEMV kernels (no heap for vectors this small).
  if (n == 1 || m == 1) {
    const bool result_is_column = n == 1;
    // y = op(M) x with M the matrix operand and x the vector one (C = A b, or C^T = B^T a^T).
    const GemmOperand<T> Mop = result_is_column ? A : B.transposed();
    const GemmOperand<T> Vop = result_is_column ? B : A;
    const Strided Ms(Mop.data, Mop.rows, Mop.cols, Eigen::OuterStride<>(Mop.ld));
    // The vector operand is one column (or row) of its stored matrix.
    const bool v_contiguous = result_is_column ? !Vop.trans : Vop.trans;
    const VecIn x(Vop.data, k, Eigen::InnerStride<>(v_contiguous ? 1 : Vop.ld));
    VecOut y(c, result_is_column ? m : n, Eigen::InnerStride<>(result_is_column ? 1 : ldc));
    if (!accumulate) y.setZero();
    if (Mop.trans)
      y.noalias() += alpha * (Ms.transpose() * x);
    else
      y.noalias() += alpha * (Ms * x);
    return;
  }

  // Thin results: C^T = op(B)^T op(A)^T has many rows, so the kernel's panels fill up.
  if (m <= kThinResultRows && n > m) {
    if (arena.t.size() < n * m) arena.t.resize(n * m);
    Eigen::Map<Mat> Ct(arena.t.data(), n, m);
    Ct.setZero();
    gebp_acc(B.transposed(), A.transposed(), Ct.data(), n, alpha, arena);
    if (accumulate)
      C += Ct.transpose();
    else
      C = Ct.transpose();
    return;
  }

  if (!accumulate) C.setZero();
  gebp_acc(A, B, c, ldc, alpha, arena);
}

}  // namespace auvplan::nn::detail
