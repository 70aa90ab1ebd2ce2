// Tests of ThrusterAllocator: the inverse of tau = H F under thruster limits.

#include "auvplan/thrusters/thruster_allocator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/core/rng.hpp"
#include "support/tolerance.hpp"

namespace auvplan::thrusters {
namespace {

// Objective written out independently of the library.
double objective(const ThrusterLayout& l, const Vec6& f, const Vec4& tau) {
  const Vec4 r = allocation_matrix(l) * f - tau;
  double j = 0.0;
  for (int i = 0; i < 4; ++i) j += l.weights(i) * r(i) * r(i);
  return j + l.effort_penalty * f.squaredNorm();
}

// KKT of the box QP: with g = dJ/dF = 2 H^T W (H F - tau) + 2 lambda F, free components
// have g = 0, components on f_min have g >= 0 (pushing down would cost), on f_max g <= 0.
::testing::AssertionResult satisfies_kkt(const ThrusterLayout& l, const Vec6& f, const Vec4& tau) {
  const Mat46 h = allocation_matrix(l);
  const Vec6 g =
      2.0 * h.transpose() * l.weights.asDiagonal() * (h * f - tau) + 2.0 * l.effort_penalty * f;
  const double tol = 1e-6 * std::max(1.0, tau.cwiseAbs().maxCoeff());
  for (int i = 0; i < 6; ++i) {
    if (f(i) < l.f_min(i) || f(i) > l.f_max(i))
      return ::testing::AssertionFailure() << "F[" << i << "] = " << f(i) << " outside limits";
    const bool at_lo = f(i) == l.f_min(i), at_hi = f(i) == l.f_max(i);
    if (at_lo && g(i) < -tol)
      return ::testing::AssertionFailure() << "F[" << i << "] at f_min with g = " << g(i);
    if (at_hi && g(i) > tol)
      return ::testing::AssertionFailure() << "F[" << i << "] at f_max with g = " << g(i);
    if (!at_lo && !at_hi && std::abs(g(i)) > tol)
      return ::testing::AssertionFailure()
             << "free F[" << i << "] = " << f(i) << " with g = " << g(i);
  }
  return ::testing::AssertionSuccess();
}

Vec4 random_tau(Rng& rng, double scale) {
  return Vec4(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale),
              rng.uniform(-scale, scale));
}

TEST(ThrusterAllocator, ForwardMapRoundTrip) {
  // Any thrust inside the limits is reproduced: tau = H F, allocate(tau) gives back tau
  // (up to the damping bias) and its own F maps to what it reports.
  const ThrusterAllocator fixed(ThrusterLayout{});
  ThrusterAllocator alloc(ThrusterLayout{});
  Rng rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    Vec6 f;
    for (int i = 0; i < 6; ++i) f(i) = rng.uniform(-20.0, 25.0);
    const Vec4 tau = fixed.wrench(f);
    EXPECT_LT((tau - allocation_matrix(ThrusterLayout{}) * f).cwiseAbs().maxCoeff(),
              test::tol::kLongChain);
    const AllocationResult r = alloc.allocate(tau);
    EXPECT_EQ(r.status, AllocationStatus::unconstrained);
    EXPECT_TRUE(r.exact);
    EXPECT_LT((r.tau_achieved - tau).norm(), 2.0 * alloc.damping_bias_bound() * tau.norm() + 1e-12);
    EXPECT_LT((alloc.wrench(r.thrust) - r.tau_achieved).norm(), test::tol::kLongChain);
    EXPECT_EQ(r.iterations, 0);
  }
}

TEST(ThrusterAllocator, UnconstrainedEqualsWeightedDampedPseudoInverse) {
  ThrusterLayout layout;
  layout.alpha << 0.5, 0.9, 0.7, 1.1;
  layout.weights << 2.0, 0.5, 1.0, 3.0;
  layout.effort_penalty = 0.05;  // large enough that the damping is plainly visible
  ThrusterAllocator alloc(layout);
  const Eigen::MatrixXd h = allocation_matrix(layout);
  const Eigen::MatrixXd w = layout.weights.asDiagonal();
  const Eigen::MatrixXd lhs = h.transpose() * w * h + 0.05 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd a = lhs.ldlt().solve(h.transpose() * w);
  EXPECT_LT((alloc.damped_pseudo_inverse() - a).cwiseAbs().maxCoeff(), test::tol::kDouble);
  Rng rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec4 tau = random_tau(rng, 15.0);
    const AllocationResult r = alloc.allocate(tau);
    ASSERT_EQ(r.status, AllocationStatus::unconstrained);
    const Vec6 expected = a * tau;
    EXPECT_LT((r.thrust - expected).cwiseAbs().maxCoeff(), test::tol::kDouble);
    EXPECT_NEAR(r.objective, objective(layout, r.thrust, tau), 1e-12 * (1 + r.objective));
    EXPECT_TRUE(r.exact);             // within the bias bound beta
    EXPECT_GT(r.wrench_error, 1e-6);  // the bias is real at lambda = 0.05
  }
}

TEST(ThrusterAllocator, VanishingDampingGivesMoorePenrosePseudoInverse) {
  // As lambda -> 0 the damped solution tends to the minimum-norm exact one, pinv(H) tau,
  // for any positive W.
  for (const Vec4& weights : {Vec4(1, 1, 1, 1), Vec4(3, 0.2, 1, 7)}) {
    ThrusterLayout layout;
    layout.alpha << 0.6, 0.8, 0.4, 1.0;
    layout.weights = weights;
    layout.effort_penalty = 1e-12;
    ThrusterAllocator alloc(layout);
    const Eigen::MatrixXd h = allocation_matrix(layout);
    const Eigen::MatrixXd pinv =
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(h).pseudoInverse();
    Rng rng(4);
    for (int trial = 0; trial < 200; ++trial) {
      const Vec4 tau = random_tau(rng, 20.0);
      const AllocationResult r = alloc.allocate(tau);
      ASSERT_EQ(r.status, AllocationStatus::unconstrained);
      const Vec6 expected = pinv * tau;
      EXPECT_LT((r.thrust - expected).cwiseAbs().maxCoeff(), test::tol::kAccumulated);
      // Now "exact" means equal within 1e-9 relative.
      EXPECT_TRUE(r.exact);
      EXPECT_LT(r.wrench_error, 1e-9 * std::max(1.0, tau.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(ThrusterAllocator, DefaultDampingBiasIsTinyAndBounded) {
  ThrusterAllocator alloc(ThrusterLayout{});
  // sigma_min^2(H) = 2 (H H^T = diag(2, 2, 2, 8)), so beta = 1e-4 / (2 + 1e-4).
  EXPECT_NEAR(alloc.damping_bias_bound(), 1e-4 / (2.0 + 1e-4), test::tol::kRoundoff);
  const Vec4 tau(30.0, 0.0, 0.0, 0.0);
  const AllocationResult r = alloc.allocate(tau);
  // Surge row has squared norm 2, so exactly tau_u * 2 / (2 + lambda) is produced.
  EXPECT_NEAR(r.tau_achieved(0), 30.0 * 2.0 / (2.0 + 1e-4), test::tol::kDouble);
  EXPECT_TRUE(r.exact);
}

TEST(ThrusterAllocator, ActiveLimitsSatisfyKkt) {
  ThrusterAllocator alloc(ThrusterLayout{});
  const ThrusterLayout layout;
  for (const Vec4& tau : {Vec4(150, 0, 0, 0), Vec4(0, 0, 120, 0), Vec4(60, 80, -30, 90),
                          Vec4(-100, 40, 0, -200), Vec4(10, 10, 10, 250)}) {
    const AllocationResult r = alloc.allocate(tau);
    EXPECT_EQ(r.status, AllocationStatus::constrained) << tau.transpose();
    EXPECT_GT(r.iterations, 0);
    EXPECT_FALSE(r.exact) << tau.transpose();
    EXPECT_TRUE(satisfies_kkt(layout, r.thrust, tau)) << tau.transpose();
    bool any = false;
    for (int i = 0; i < 6; ++i) {
      const bool on_limit = r.thrust(i) == layout.f_min(i) || r.thrust(i) == layout.f_max(i);
      EXPECT_EQ(r.saturated[static_cast<std::size_t>(i)], on_limit) << i;
      any = any || on_limit;
    }
    EXPECT_TRUE(any);
    EXPECT_NEAR(r.objective, objective(layout, r.thrust, tau), 1e-9 * (1 + r.objective));
  }
}

TEST(ThrusterAllocator, DenseGridFindsNoBetterThrust) {
  const ThrusterLayout layout;
  ThrusterAllocator alloc(layout);
  for (const Vec4& tau : {Vec4(150, 0, 0, 0), Vec4(60, 80, -30, 90), Vec4(-100, 40, 70, -200)}) {
    const AllocationResult r = alloc.allocate(tau);
    ASSERT_EQ(r.status, AllocationStatus::constrained);
    const double best = objective(layout, r.thrust, tau);
    // Coarse global grid over the whole box, 10 levels per thruster (step 10 N).
    double grid_best = std::numeric_limits<double>::infinity();
    Vec6 f;
    for (int a = 0; a < 10; ++a)
      for (int b = 0; b < 10; ++b)
        for (int c = 0; c < 10; ++c)
          for (int d = 0; d < 10; ++d)
            for (int e = 0; e < 10; ++e)
              for (int g = 0; g < 10; ++g) {
                f << -40 + 10 * a, -40 + 10 * b, -40 + 10 * c, -40 + 10 * d, -40 + 10 * e,
                    -40 + 10 * g;
                grid_best = std::min(grid_best, objective(layout, f, tau));
              }
    EXPECT_LE(best, grid_best) << tau.transpose();
    // Fine local grids over every pair of thrusters (0.05 N steps, +-1 N), clipped to the box.
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        for (int p = -20; p <= 20; ++p)
          for (int q = -20; q <= 20; ++q) {
            f = r.thrust;
            f(i) = std::clamp(f(i) + 0.05 * p, layout.f_min(i), layout.f_max(i));
            f(j) = std::clamp(f(j) + 0.05 * q, layout.f_min(j), layout.f_max(j));
            ASSERT_GE(objective(layout, f, tau), best - 1e-9 * best)
                << tau.transpose() << " pair " << i << j;
          }
  }
}

TEST(ThrusterAllocator, UnreachableHeaveGetsNearestReachableWrench) {
  const ThrusterLayout layout;
  ThrusterAllocator alloc(layout);
  {
    const AllocationResult r = alloc.allocate(Vec4(0, 0, 1000, 0));
    EXPECT_EQ(r.status, AllocationStatus::constrained);
    EXPECT_EQ(r.thrust(4), 50.0);
    EXPECT_EQ(r.thrust(5), 50.0);
    EXPECT_LT(r.thrust.head<4>().cwiseAbs().maxCoeff(), test::tol::kDouble);
    EXPECT_EQ(r.tau_achieved(2), 100.0);
    EXPECT_LT(
        std::abs(r.tau_achieved(0)) + std::abs(r.tau_achieved(1)) + std::abs(r.tau_achieved(3)),
        test::tol::kDouble);
    EXPECT_EQ(r.saturated, (std::array<bool, 6>{false, false, false, false, true, true}));
    EXPECT_FALSE(r.exact);
    EXPECT_NEAR(r.wrench_error, 900.0, test::tol::kAccumulated);
  }
  {
    // Heave saturates; surge, sway and yaw are unaffected (H is block diagonal) and come
    // out exactly as they would alone.
    const Vec4 tau(30, -20, 1000, 5);
    const AllocationResult r = alloc.allocate(tau);
    const AllocationResult alone = alloc.allocate(Vec4(30, -20, 0, 5));
    EXPECT_EQ(r.tau_achieved(2), 100.0);
    for (int i : {0, 1, 3})
      EXPECT_NEAR(r.tau_achieved(i), alone.tau_achieved(i), test::tol::kAccumulated) << i;
    EXPECT_NEAR(r.wrench_error, 900.0, test::tol::kAccumulated);
    EXPECT_TRUE(satisfies_kkt(layout, r.thrust, tau));
  }
}

TEST(ThrusterAllocator, RandomDemandsNeverExceedSaturationAndAreOptimal) {
  const ThrusterLayout layout;
  ThrusterAllocator alloc(layout);
  Rng rng(2024);
  int constrained = 0, max_iterations = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec4 tau = random_tau(rng, 300.0);
    const AllocationResult r = alloc.allocate(tau);
    ASSERT_TRUE(r.status == AllocationStatus::unconstrained ||
                r.status == AllocationStatus::constrained)
        << to_string(r.status);
    ASSERT_TRUE((r.thrust.array() >= layout.f_min.array()).all()) << r.thrust.transpose();
    ASSERT_TRUE((r.thrust.array() <= layout.f_max.array()).all()) << r.thrust.transpose();
    ASSERT_TRUE(satisfies_kkt(layout, r.thrust, tau))
        << "trial " << trial << " tau " << tau.transpose();
    constrained += r.status == AllocationStatus::constrained ? 1 : 0;
    max_iterations = std::max(max_iterations, r.iterations);
  }
  // The range of tau is well beyond the thrusters' reach, so most demands saturate.
  EXPECT_GT(constrained, 900);
  EXPECT_LE(max_iterations, 20);
}

ThrusterLayout asymmetric_layout() {
  ThrusterLayout layout;
  layout.alpha << 0.4, 0.7, 1.0, 0.2;
  layout.f_min << -10, -30, -5, -40, -20, 0;
  layout.f_max << 40, 10, 30, 5, 20, 60;
  layout.weights << 1.0, 4.0, 0.5, 2.0;
  layout.effort_penalty = 1e-3;
  return layout;
}

TEST(ThrusterAllocator, NloptAndActiveSetAgree) {
  for (ThrusterLayout layout : {ThrusterLayout{}, asymmetric_layout()}) {
    ThrusterAllocator active(layout);
    layout.solver = AllocationSolver::nlopt;
    ThrusterAllocator nlopt(layout);
    Rng rng(77);
    for (int trial = 0; trial < 300; ++trial) {
      const Vec4 tau = random_tau(rng, 250.0);
      const AllocationResult a = active.allocate(tau);
      const AllocationResult b = nlopt.allocate(tau);
      ASSERT_EQ(a.status, b.status) << to_string(b.status) << " trial " << trial;
      // NLopt stops at its own relative tolerance, not at the exact optimum
      constexpr double kNloptTol = 1e-6;
      EXPECT_LT((a.thrust - b.thrust).cwiseAbs().maxCoeff(), kNloptTol) << "trial " << trial;
      EXPECT_EQ(a.saturated, b.saturated) << "trial " << trial;
      // The exact solver is never beaten.
      EXPECT_LE(a.objective, b.objective * (1 + 1e-12)) << "trial " << trial;
      EXPECT_TRUE((b.thrust.array() >= layout.f_min.array()).all());
      EXPECT_TRUE((b.thrust.array() <= layout.f_max.array()).all());
    }
  }
}

TEST(ThrusterAllocator, AsymmetricLimitsAndWeights) {
  // Per-thruster limits and non-unit weights reach the solver: KKT holds for them.
  const ThrusterLayout layout = asymmetric_layout();
  ThrusterAllocator alloc(layout);
  Rng rng(8);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec4 tau = random_tau(rng, 120.0);
    const AllocationResult r = alloc.allocate(tau);
    ASSERT_TRUE(satisfies_kkt(layout, r.thrust, tau))
        << "trial " << trial << " tau " << tau.transpose();
  }
}

TEST(ThrusterAllocator, NonFiniteDemandIsReportedNotAllocated) {
  ThrusterAllocator alloc(ThrusterLayout{});
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const AllocationResult r = alloc.allocate(Vec4(1, 2, bad, 3));
    EXPECT_EQ(r.status, AllocationStatus::invalid_input);
    EXPECT_EQ(r.thrust, Vec6::Zero());
    EXPECT_FALSE(r.exact);
  }
  // The allocator still works afterwards.
  EXPECT_EQ(alloc.allocate(Vec4(1, 2, 3, 4)).status, AllocationStatus::unconstrained);
}

TEST(ThrusterAllocator, ZeroDemandGivesZeroThrust) {
  ThrusterAllocator alloc(ThrusterLayout{});
  const AllocationResult r = alloc.allocate(Vec4::Zero());
  EXPECT_EQ(r.thrust, Vec6::Zero());
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.status, AllocationStatus::unconstrained);
}

TEST(ThrusterAllocator, ConstructorRejectsInvalidLayout) {
  ThrusterLayout layout;
  layout.alpha = Vec4::Zero();
  try {
    const ThrusterAllocator alloc(layout);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("thrusters.alpha"), std::string::npos) << e.what();
  }
}

TEST(ThrusterAllocator, MovedAllocatorStillWorks) {
  for (AllocationSolver solver : {AllocationSolver::active_set, AllocationSolver::nlopt}) {
    ThrusterLayout layout;
    layout.solver = solver;
    ThrusterAllocator a(layout);
    const AllocationResult before = a.allocate(Vec4(150, 10, 0, 0));
    ThrusterAllocator b(std::move(a));
    const AllocationResult after = b.allocate(Vec4(150, 10, 0, 0));
    EXPECT_EQ(before.thrust, after.thrust) << to_string(solver);
  }
}

TEST(AllocationStatus, Strings) {
  EXPECT_EQ(to_string(AllocationStatus::unconstrained), "unconstrained");
  EXPECT_EQ(to_string(AllocationStatus::constrained), "constrained");
  EXPECT_EQ(to_string(AllocationStatus::iteration_limit), "iteration_limit");
  EXPECT_EQ(to_string(AllocationStatus::solver_failed), "solver_failed");
  EXPECT_EQ(to_string(AllocationStatus::invalid_input), "invalid_input");
}

}  // namespace
}  // namespace auvplan::thrusters
