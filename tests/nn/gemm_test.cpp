// The private GEMM helper against Eigen's own product, over every dispatch path
// (blocked kernel, thin result computed transposed, matrix-vector), every transpose
// combination, padded leading dimensions, overwrite and accumulate.

#include "nn/gemm.hpp"

#include <gtest/gtest.h>

#include <tuple>

#include "nn/nn_test_util.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::nn {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Stores op(X) = `rows x cols` either as such or transposed, inside a buffer with 3 extra
// rows so the leading dimension exceeds the stored row count.
struct Stored {
  MatrixXd buffer;
  Index rows, cols;
  bool trans;
  detail::GemmOperand<double> operand() const {
    return {buffer.data(), rows, cols, buffer.rows(), trans};
  }
  MatrixXd op() const {
    const MatrixXd stored = buffer.topRows(rows);
    return trans ? MatrixXd(stored.transpose()) : stored;
  }
};

Stored make(Rng& rng, Index op_rows, Index op_cols, bool trans) {
  const Index r = trans ? op_cols : op_rows, c = trans ? op_rows : op_cols;
  return {test::random_matrix(rng, r + 3, c), r, c, trans};
}

TEST(Gemm, MatchesEigenOnEveryPath) {
  Rng rng(17);
  Eigen::VectorXd pa, pb, pt;
  detail::GemmArena<double> arena{pa, pb, pt};
  // (m, n, k): blocked, thin rows (m <= 16 < n), single row, single column, k = 1,
  // a large k that needs several depth blocks, and a thin result that is not wider.
  const std::vector<std::tuple<Index, Index, Index>> shapes = {
      {40, 33, 29}, {4, 50, 37}, {1, 45, 20},   {30, 1, 25},
      {1, 1, 9},    {35, 28, 1}, {20, 17, 700}, {12, 12, 30}};
  int cases = 0;
  for (const auto& [m, n, k] : shapes)
    for (bool ta : {false, true})
      for (bool tb : {false, true})
        for (bool accumulate : {false, true}) {
          SCOPED_TRACE(testing::Message() << m << "x" << n << "x" << k << " ta " << ta << " tb "
                                          << tb << " acc " << accumulate);
          const Stored A = make(rng, m, k, ta), B = make(rng, k, n, tb);
          MatrixXd C = test::random_matrix(rng, m + 2, n);  // padded ldc too
          const MatrixXd C0 = C;
          detail::gemm(A.operand(), B.operand(), C.data(), C.rows(), 0.5, accumulate, arena);
          const MatrixXd expected =
              (accumulate ? MatrixXd(C0.topRows(m)) : MatrixXd::Zero(m, n)) + 0.5 * A.op() * B.op();
          EXPECT_LT(auvplan::test::rel_error(C.topRows(m), expected),
                    auvplan::test::tol::kLongChain);
          // Rows beyond m inside the leading dimension are untouched.
          EXPECT_EQ(C.bottomRows(2), C0.bottomRows(2));
          ++cases;
        }
  EXPECT_EQ(cases, 64);
}

TEST(Gemm, ZeroDepthOverwritesWithZeros) {
  Eigen::VectorXd pa, pb, pt;
  detail::GemmArena<double> arena{pa, pb, pt};
  MatrixXd A(3, 0), B(0, 4), C = MatrixXd::Ones(3, 4);
  detail::gemm<double>({A.data(), 3, 0, 3}, {B.data(), 0, 4, 1}, C.data(), 3, 1.0, true, arena);
  EXPECT_EQ(C, MatrixXd::Ones(3, 4));
  detail::gemm<double>({A.data(), 3, 0, 3}, {B.data(), 0, 4, 1}, C.data(), 3, 1.0, false, arena);
  EXPECT_EQ(C, MatrixXd::Zero(3, 4));
}

}  // namespace
}  // namespace auvplan::nn
