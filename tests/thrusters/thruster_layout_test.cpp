// Tests of the six-thruster layout (Remark 1): H, validation, enum strings.

#include "auvplan/thrusters/thruster_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::thrusters {
namespace {

// Scalar loop: GCC 12 with -march=native warns falsely (-Wuninitialized) inside the
// AVX-512 reduction of (a - b).cwiseAbs().maxCoeff() for 4 x 6 matrices.
double max_abs_diff(const Mat46& a, const Mat46& b) {
  double worst = 0.0;
  for (int i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a(i) - b(i)));
  return worst;
}

bool has_issue(const Issues& issues, const std::string& path, const std::string& fragment) {
  for (const Issue& i : issues)
    if (i.path == path && i.message.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(AllocationMatrix, GoldenForDefaultLayout) {
  // alpha_i = pi/4: cos = sin = sqrt(2)/2 =: r, and H4i = -(r + r) = -sqrt(2) or +sqrt(2).
  const double r = std::sqrt(2.0) / 2.0, q = std::sqrt(2.0);
  Mat46 expected;
  expected << -r, -r, -r, -r, 0, 0,  //
      r, -r, r, -r, 0, 0,            //
      0, 0, 0, 0, 1, 1,              //
      -q, -q, q, q, 0, 0;
  const Mat46 h = allocation_matrix(ThrusterLayout{});
  EXPECT_LT(max_abs_diff(h, expected), test::tol::kRoundoff) << h;
  // Its rows are orthogonal with squared norms 2, 2, 2, 8.
  Mat4 hht_expected = Mat4::Zero();
  hht_expected.diagonal() << 2, 2, 2, 8;
  EXPECT_LT((h * h.transpose() - hht_expected).cwiseAbs().maxCoeff(), test::tol::kShortChain);
}

TEST(AllocationMatrix, GoldenForMixedAngles) {
  ThrusterLayout layout;
  layout.alpha << 0.0, kPi / 2, kPi / 6, -kPi / 3;
  const Mat46 h = allocation_matrix(layout);
  // alpha_1 = 0: column (-1, 0, 0, -1); alpha_2 = pi/2: (0, -1, 0, -1);
  // alpha_3 = pi/6: (-sqrt3/2, 1/2, 0, 1/2 + sqrt3/2); alpha_4 = -pi/3: (-1/2, sqrt3/2, 0, 1/2 -
  // sqrt3/2).
  const double s3 = std::sqrt(3.0);
  Mat46 expected;
  expected << -1, 0, -s3 / 2, -0.5, 0, 0,  //
      0, -1, 0.5, s3 / 2, 0, 0,            //
      0, 0, 0, 0, 1, 1,                    //
      -1, -1, 0.5 + s3 / 2, 0.5 - s3 / 2, 0, 0;
  EXPECT_LT(max_abs_diff(h, expected), test::tol::kRoundoff) << h;
}

TEST(AllocationMatrix, YawRowIsMomentOfUnitLeverArms) {
  // Reading of the printed H41..H44: thruster i at body (x_i, y_i) pushing along
  // d_i = (H1i, H2i) gives yaw moment x_i d_y - y_i d_x.
  const double px[4] = {-1, 1, 1, -1}, py[4] = {-1, -1, 1, 1};
  Rng rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    ThrusterLayout layout;
    for (int i = 0; i < 4; ++i) layout.alpha(i) = rng.uniform(-kPi, kPi);
    const Mat46 h = allocation_matrix(layout);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(h(3, i), px[i] * h(1, i) - py[i] * h(0, i), test::tol::kShortChain);
      EXPECT_NEAR(std::hypot(h(0, i), h(1, i)), 1.0,
                  test::tol::kRoundoff);  // unit thrust direction
    }
  }
}

TEST(ThrusterLayout, DefaultsAreValid) {
  const ThrusterLayout layout;
  const Issues issues = validate(layout);
  EXPECT_TRUE(issues.empty()) << format_issues(issues);
  EXPECT_EQ(layout.solver, AllocationSolver::active_set);
  EXPECT_EQ(layout.f_min, Vec6::Constant(-40.0));
  EXPECT_EQ(layout.f_max, Vec6::Constant(50.0));
  EXPECT_EQ(layout.effort_penalty, 1e-4);
}

TEST(ThrusterLayout, DegenerateLayoutIsReportedWithRank) {
  ThrusterLayout layout;
  layout.alpha = Vec4::Zero();  // every horizontal thruster along x: no sway, H rank 3
  const Issues issues = validate(layout);
  ASSERT_EQ(issues.size(), 1u) << format_issues(issues);
  EXPECT_EQ(issues[0].path, "thrusters.alpha");
  EXPECT_NE(issues[0].message.find("rank 3"), std::string::npos) << issues[0].message;

  // All thrusters across the body (alpha = pi/2): no surge force, rank 3 again.
  layout.alpha = Vec4::Constant(kPi / 2);
  EXPECT_TRUE(has_issue(validate(layout), "thrusters.alpha", "rank 3"))
      << format_issues(validate(layout));

  // A small change of one angle restores full rank.
  layout.alpha << 0.0, 0.0, 0.0, 0.1;
  EXPECT_TRUE(validate(layout).empty()) << format_issues(validate(layout));
}

TEST(ThrusterLayout, ValidateCollectsEveryProblemWithItsPath) {
  ThrusterLayout layout;
  layout.alpha(1) = std::numeric_limits<double>::quiet_NaN();
  layout.f_min(0) = 5.0;    // > 0: zero thrust infeasible
  layout.f_max(2) = -45.0;  // < 0, and below f_min[2] = -40
  layout.f_min(3) = 0.0;    // equal to f_max: empty range
  layout.f_max(3) = 0.0;
  layout.f_max(5) = std::numeric_limits<double>::infinity();
  layout.weights(2) = 0.0;
  layout.effort_penalty = 0.0;
  const Issues issues = validate(layout);
  EXPECT_TRUE(has_issue(issues, "thrusters.alpha[1]", "finite")) << format_issues(issues);
  EXPECT_TRUE(has_issue(issues, "thrusters.f_min[0]", "<= 0"));
  EXPECT_TRUE(
      has_issue(issues, "thrusters.f_max[2]", ">= 0 (zero thrust must be feasible), got -45"));
  EXPECT_TRUE(has_issue(issues, "thrusters.f_min[2]", "must be < f_max[2] = -45, got -40"));
  EXPECT_TRUE(has_issue(issues, "thrusters.f_min[3]", "must be < f_max[3] = 0, got 0"));
  EXPECT_TRUE(has_issue(issues, "thrusters.f_max[5]", "finite"));
  EXPECT_TRUE(has_issue(issues, "thrusters.weights[2]", "must be > 0, got 0"));
  EXPECT_TRUE(has_issue(issues, "thrusters.effort_penalty", "must be > 0, got 0"));
  EXPECT_EQ(issues.size(), 8u) << format_issues(issues);
}

TEST(AllocationSolver, StringsRoundTrip) {
  for (AllocationSolver s : {AllocationSolver::active_set, AllocationSolver::nlopt}) {
    AllocationSolver parsed =
        s == AllocationSolver::nlopt ? AllocationSolver::active_set : AllocationSolver::nlopt;
    ASSERT_TRUE(parse_allocation_solver(to_string(s), parsed));
    EXPECT_EQ(parsed, s);
  }
  AllocationSolver untouched = AllocationSolver::nlopt;
  EXPECT_FALSE(parse_allocation_solver("slsqp", untouched));
  EXPECT_EQ(untouched, AllocationSolver::nlopt);
}

}  // namespace
}  // namespace auvplan::thrusters
