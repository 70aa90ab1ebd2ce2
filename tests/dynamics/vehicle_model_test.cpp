// Tests of the 4-DOF model (1) and its discretisation (6).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/dynamics/vehicle_model.hpp"
#include "support/numeric.hpp"
#include "support/tolerance.hpp"

namespace auvplan::dynamics {
namespace {

VehicleModel make_model(Integrator integrator, double dt, double net_buoyancy = 0.0) {
  VehicleParams p;
  p.integrator = integrator;
  p.dt = dt;
  p.net_buoyancy = net_buoyancy;
  return VehicleModel(p);
}

Vec4 random_vec(Rng& rng, double lo, double hi) {
  return Vec4(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
}

// ---- invariants of the matrices --------------------------------------------

TEST(VehicleModel, MatricesMatchModel1) {
  const VehicleModel model = make_model(Integrator::euler, 0.1, 3.0);
  const Vec4 nu(0.7, -0.4, 0.2, -0.3);
  Mat4 m_expected = Mat4::Zero();
  m_expected.diagonal() << 11.5, 19.6, 19.6, 35.3;
  EXPECT_EQ(model.mass_matrix(), m_expected);

  Mat4 c_expected = Mat4::Zero();
  c_expected(0, 3) = -19.6 * -0.4;
  c_expected(1, 3) = 11.5 * 0.7;
  c_expected(3, 0) = 19.6 * -0.4;
  c_expected(3, 1) = -11.5 * 0.7;
  EXPECT_EQ(model.coriolis(nu), c_expected);

  Mat4 d_expected = Mat4::Zero();
  d_expected.diagonal() << 16.0 + 29.4 * 0.7, 17.8 + 28.3 * 0.4, 25.6 + 26.8 * 0.2,
      25.4 + 21.6 * 0.3;
  EXPECT_EQ(model.damping(nu), d_expected);

  // Positive net buoyancy enters g with a minus sign so that it lifts the vehicle.
  EXPECT_EQ(model.restoring(Vec4(1, 2, -3, 0.5)), Vec4(0, 0, -3.0, 0));
  const StateDerivative d = model.derivative(VehicleState{}, Vec4::Zero());
  EXPECT_DOUBLE_EQ(d.nu_dot(2), 3.0 / 19.6);
  EXPECT_GT(d.nu_dot(2), 0.0);
}

TEST(VehicleModel, CoriolisIsSkewSoItDoesNoWork) {
  const VehicleModel model = make_model(Integrator::euler, 0.1);
  Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Vec4 nu = random_vec(rng, -3.0, 3.0);
    const Mat4 c = model.coriolis(nu);
    EXPECT_EQ(c + c.transpose(), Mat4::Zero());
    EXPECT_NEAR(nu.dot(c * nu), 0.0, test::tol::kDouble);
  }
}

TEST(VehicleModel, DerivativeEqualsMatrixFormOfModel1) {
  // derivative() expands C(v) v and D(v) v by hand; check it against the matrices.
  const VehicleModel model = make_model(Integrator::euler, 0.1, -4.0);
  Rng rng(12);
  for (int i = 0; i < 500; ++i) {
    VehicleState s;
    s.eta = random_vec(rng, -10.0, 10.0);
    s.nu = random_vec(rng, -2.0, 2.0);
    const Vec4 tau = random_vec(rng, -50.0, 50.0);
    const StateDerivative d = model.derivative(s, tau);
    const Vec4 eta_dot = VehicleModel::rotation(s.eta(3)) * s.nu;
    const Vec4 rhs =
        tau - model.coriolis(s.nu) * s.nu - model.damping(s.nu) * s.nu - model.restoring(s.eta);
    const Vec4 nu_dot = model.mass_matrix().inverse() * rhs;
    EXPECT_LT(test::rel_error(d.eta_dot, eta_dot), test::tol::kShortChain);
    EXPECT_LT(test::rel_error(d.nu_dot, nu_dot), test::tol::kShortChain);
  }
}

TEST(VehicleModel, RotationIsOrthonormal) {
  Rng rng(13);
  for (int i = 0; i < 1000; ++i) {
    const double psi = rng.uniform(-10.0, 10.0);
    const Mat4 j = VehicleModel::rotation(psi);
    EXPECT_LT((j.transpose() * j - Mat4::Identity()).cwiseAbs().maxCoeff(), test::tol::kRoundoff);
    EXPECT_NEAR(j.determinant(), 1.0, test::tol::kRoundoff);
    EXPECT_LT((j.transpose() - VehicleModel::rotation(-psi)).cwiseAbs().maxCoeff(),
              test::tol::kRoundoff);
  }
  // psi = pi/2: body surge points along inertial +y.
  const Vec4 surge_world = VehicleModel::rotation(kPi / 2) * Vec4(1, 0, 0, 0);
  EXPECT_LT((surge_world - Vec4(0, 1, 0, 0)).norm(), test::tol::kRoundoff);
}

// ---- invariants of the trajectory --------------------------------------------

TEST(VehicleStep, AtRestWithNeutralBuoyancyStaysExactlyAtRest) {
  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    const VehicleModel model = make_model(integrator, 0.1);
    VehicleState s;
    s.eta << 1.5, -2.0, -3.0, 0.5;
    const Vec4 eta0 = s.eta;
    for (int k = 0; k < 1000; ++k) step(model, s, Vec4::Zero());
    EXPECT_EQ(s.eta, eta0) << to_string(integrator);
    EXPECT_EQ(s.nu, Vec4::Zero()) << to_string(integrator);
  }
}

TEST(VehicleStep, PositiveNetBuoyancyRaisesTheVehicle) {
  const VehicleModel model = make_model(Integrator::rk4, 0.1, 5.0);
  VehicleState s;
  s.eta << 0, 0, -3, 0;
  for (int k = 0; k < 50; ++k) step(model, s, Vec4::Zero());
  EXPECT_GT(s.nu(2), 0.0);
  EXPECT_GT(s.eta(2), -3.0);
  // Terminal heave speed solves k_w w + k_ww w^2 = B.
  for (int k = 0; k < 500; ++k) step(model, s, Vec4::Zero());
  const double w_terminal = (-25.6 + std::sqrt(25.6 * 25.6 + 4.0 * 26.8 * 5.0)) / (2.0 * 26.8);
  EXPECT_NEAR(s.nu(2), w_terminal, test::tol::kAccumulated);
}

// u(t) for m u' = -(k_u + k_uu |u|) u, u0 > 0 (Bernoulli equation; y = 1/u is linear).
double surge_decay(double u0, double t) {
  const double m = 11.5, k = 16.0, kq = 29.4;
  return k / ((k / u0 + kq) * std::exp(k * t / m) - kq);
}
// x(t) = integral of u: (m/k_uu) ln((K e^{k t/m} - k_uu) u0 / k) - (k/k_uu) t, K = k/u0 + k_uu.
double surge_distance(double u0, double t) {
  const double m = 11.5, k = 16.0, kq = 29.4;
  const double big_k = k / u0 + kq;
  return (m / kq) * std::log((big_k * std::exp(k * t / m) - kq) * u0 / k) - (k / kq) * t;
}

TEST(VehicleStep, SurgeDecayMatchesClosedForm) {
  const double u0 = 1.2, dt = 0.01;
  const int n = 200;  // 2 s
  {
    // RK4's local error scales with dt^5 u^(5), and u^(5) ~ (a + 2 b u0)^4 u' is large
    // early on (rate 7.5 1/s), so 1e-8 needs dt = 2 ms (at 10 ms the error is 1.1e-8).
    const double dt_rk4 = 0.002;
    const VehicleModel model = make_model(Integrator::rk4, dt_rk4);
    VehicleState s;
    s.nu(0) = u0;
    for (int k = 1; k <= 1000; ++k) {
      step(model, s, Vec4::Zero());
      ASSERT_NEAR(s.nu(0), surge_decay(u0, k * dt_rk4), test::tol::kDoubleLoose) << "step " << k;
      ASSERT_NEAR(s.eta(0), surge_distance(u0, k * dt_rk4), test::tol::kDoubleLoose)
          << "step " << k;
    }
    EXPECT_EQ(s.nu.tail<3>(), Vec3::Zero());
    EXPECT_EQ(s.eta.tail<3>(), Vec3::Zero());
  }
  {
    // Euler's global error obeys |e(t)| <= t dt/2 max|u''| here: f(u) = -(a u + b u^2)
    // has f' in [-(a + 2 b u0), -a], so |1 + dt f'| <= 1 and errors never grow;
    // u'' = (a + 2 b u)(a u + b u^2) is largest at u0 because u decreases.
    const double a = 16.0 / 11.5, b = 29.4 / 11.5;
    const double upp_max = (a + 2 * b * u0) * (a * u0 + b * u0 * u0);
    const VehicleModel model = make_model(Integrator::euler, dt);
    VehicleState s;
    s.nu(0) = u0;
    double worst_ratio = 0.0;
    for (int k = 1; k <= n; ++k) {
      step(model, s, Vec4::Zero());
      const double t = k * dt, err = std::abs(s.nu(0) - surge_decay(u0, t));
      const double bound = t * dt / 2 * upp_max;
      ASSERT_LE(err, bound) << "step " << k;
      worst_ratio = std::max(worst_ratio, err / bound);
    }
    // The bound is tight (the error reaches 96% of it), so the error really is O(dt).
    EXPECT_GT(worst_ratio, 0.5);
  }
}

TEST(VehicleStep, KineticEnergyNeverRisesUnderDampingOnly) {
  const VehicleModel model = make_model(Integrator::rk4, 0.01);
  Rng rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    VehicleState s;
    s.eta << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 0), rng.uniform(-kPi, kPi);
    s.nu = random_vec(rng, -2.0, 2.0);
    double energy = model.kinetic_energy(s.nu);
    const double energy0 = energy;
    for (int k = 0; k < 300; ++k) {
      step(model, s, Vec4::Zero());
      const double next = model.kinetic_energy(s.nu);
      ASSERT_LE(next, energy * (1.0 + 1e-14)) << "trial " << trial << " step " << k;
      energy = next;
    }
    EXPECT_LT(energy, 0.05 * energy0) << "trial " << trial;
  }
}

TEST(VehicleStep, YawRotationOfInitialPoseRotatesTrajectory) {
  Rng rng(31);
  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    const VehicleModel model = make_model(integrator, 0.1, 1.5);
    for (int trial = 0; trial < 20; ++trial) {
      const double phi = rng.uniform(-kPi, kPi);
      const double c = std::cos(phi), s = std::sin(phi);
      VehicleState a;
      a.eta << rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 0), rng.uniform(-kPi, kPi);
      a.nu = random_vec(rng, -1.0, 1.0);
      VehicleState b = a;
      b.eta(0) = c * a.eta(0) - s * a.eta(1);
      b.eta(1) = s * a.eta(0) + c * a.eta(1);
      b.eta(3) = wrap_angle(a.eta(3) + phi);
      for (int k = 0; k < 100; ++k) {
        // Body-frame input, the same for both vehicles.
        const Vec4 tau(20 * std::sin(0.3 * k), 10 * std::cos(0.2 * k), -5.0, 3 * std::sin(0.1 * k));
        step(model, a, tau);
        step(model, b, tau);
        // Body velocities do not depend on the pose at all.
        ASSERT_EQ(a.nu, b.nu);
        ASSERT_NEAR(b.eta(0), c * a.eta(0) - s * a.eta(1), test::tol::kAccumulated);
        ASSERT_NEAR(b.eta(1), s * a.eta(0) + c * a.eta(1), test::tol::kAccumulated);
        ASSERT_NEAR(b.eta(2), a.eta(2), test::tol::kDouble);
        ASSERT_NEAR(wrap_angle(b.eta(3) - a.eta(3) - phi), 0.0, test::tol::kAccumulated);
      }
    }
  }
}

TEST(VehicleStep, PsiStaysWrappedUnderConstantYawTorque) {
  const VehicleModel model = make_model(Integrator::euler, 0.1);
  VehicleState s;
  s.eta(3) = 3.0;
  const Vec4 tau(0, 0, 0, 50.0);
  double unwrapped = s.eta(3);
  for (int k = 0; k < 2000; ++k) {
    // Euler advances psi by exactly dt * r(k).
    unwrapped += 0.1 * s.nu(3);
    step(model, s, tau);
    ASSERT_GT(s.eta(3), -kPi);
    ASSERT_LE(s.eta(3), kPi);
    ASSERT_NEAR(std::remainder(unwrapped - s.eta(3), 2 * kPi), 0.0, test::tol::kAccumulated);
  }
  // r settles at k_r r + k_rr r^2 = 50, so the vehicle really went round many times.
  EXPECT_NEAR(s.nu(3), (-25.4 + std::sqrt(25.4 * 25.4 + 4 * 21.6 * 50.0)) / (2 * 21.6),
              test::tol::kAccumulated);
  EXPECT_GT(unwrapped, 30 * 2 * kPi);
}

// ---- integrator order --------------------------------------------------------

// Sinusoidal wrench sampled and held every 0.1 s (a control period). All step sizes
// below divide 0.1 s, so every run solves the same piecewise-smooth ODE and the
// integrators' orders are visible. Offsets keep u, v, w, r away from 0 where the
// |x| x damping is not smooth.
VehicleState manoeuvre(Integrator integrator, double dt) {
  const VehicleModel model = make_model(integrator, dt, 1.0);
  const int per_hold = static_cast<int>(std::lround(0.1 / dt));
  VehicleState s;
  s.eta << 0.0, 0.0, -3.0, 0.2;
  s.nu << 0.6, 0.3, 0.2, 0.3;
  for (int hold = 0; hold < 20; ++hold) {  // 2 s
    const double t = 0.1 * hold;
    const Vec4 tau(30 + 10 * std::sin(2 * t), 15 + 5 * std::cos(3 * t), 8 + 3 * std::sin(t),
                   10 + 4 * std::sin(2 * t));
    for (int k = 0; k < per_hold; ++k) step(model, s, tau);
  }
  return s;
}

double state_error(const VehicleState& a, const VehicleState& b) {
  Vec4 deta = a.eta - b.eta;
  deta(3) = wrap_angle(deta(3));
  return std::sqrt(deta.squaredNorm() + (a.nu - b.nu).squaredNorm());
}

TEST(VehicleStep, ManoeuvreKeepsVelocitiesAwayFromZero) {
  // Precondition of the order test below: no sign change, so the ODE is smooth.
  const VehicleModel model = make_model(Integrator::rk4, 0.01, 1.0);
  VehicleState s;
  s.eta << 0.0, 0.0, -3.0, 0.2;
  s.nu << 0.6, 0.3, 0.2, 0.3;
  for (int hold = 0; hold < 20; ++hold) {
    const double t = 0.1 * hold;
    const Vec4 tau(30 + 10 * std::sin(2 * t), 15 + 5 * std::cos(3 * t), 8 + 3 * std::sin(t),
                   10 + 4 * std::sin(2 * t));
    for (int k = 0; k < 10; ++k) {
      step(model, s, tau);
      ASSERT_GT(s.nu.minCoeff(), 0.05);
    }
  }
}

TEST(VehicleStep, EulerIsFirstOrderAndRk4FourthOrder) {
  const VehicleState reference = manoeuvre(Integrator::rk4, 1e-4);
  const double e1 = state_error(manoeuvre(Integrator::euler, 0.01), reference);
  const double e2 = state_error(manoeuvre(Integrator::euler, 0.005), reference);
  EXPECT_GT(e1 / e2, 1.8);
  EXPECT_LT(e1 / e2, 2.2);
  // 0.05 -> 0.025 gives 17.9, still pre-asymptotic; 0.025 -> 0.0125 gives 16.9.
  const double r1 = state_error(manoeuvre(Integrator::rk4, 0.025), reference);
  const double r2 = state_error(manoeuvre(Integrator::rk4, 0.0125), reference);
  EXPECT_GT(r1 / r2, 14.0);
  EXPECT_LT(r1 / r2, 18.0);
  // The reference is far more accurate than what it judges.
  EXPECT_GT(r2, 1e3 * state_error(manoeuvre(Integrator::rk4, 2e-4), reference));
}

// ---- golden trajectory --------------------------------------------------------

TEST(VehicleStep, GoldenFiveEulerSteps) {
  const VehicleModel model = make_model(Integrator::euler, 0.1, 2.0);
  VehicleState s;
  s.eta << 1.0, -2.0, -3.0, 0.3;
  s.nu << 0.5, -0.2, 0.1, 0.05;
  const Vec4 tau(10.0, 5.0, -2.0, 1.0);

  // Step 1 by hand from eq. (6), Table II, B = 2 N, dt = 0.1 s:
  //   x'   = cos(0.3) 0.5 - sin(0.3) (-0.2),  y' = sin(0.3) 0.5 + cos(0.3) (-0.2)
  //   u(1) = 0.5 + 0.1 (10 - 19.6 * 0.2 * 0.05 - (16 + 29.4 * 0.5) 0.5) / 11.5
  //         (C v)_1 = -m_v v r = -19.6 (-0.2)(0.05) = +0.196, so tau_u - (C v)_1 = 10 - 0.196
  //   v(1) = -0.2 + 0.1 (5 - 11.5 * 0.5 * 0.05 - (17.8 + 28.3 * 0.2)(-0.2)) / 19.6
  //   w(1) = 0.1 + 0.1 (-2 - (25.6 + 26.8 * 0.1) 0.1 + 2) / 19.6
  //   r(1) = 0.05 + 0.1 (1 - (19.6 - 11.5)(0.5)(-0.2) - (25.4 + 21.6 * 0.05) 0.05) / 35.3
  const double c = std::cos(0.3), sn = std::sin(0.3);
  step(model, s, tau);
  EXPECT_NEAR(s.eta(0), 1.0 + 0.1 * (c * 0.5 + sn * 0.2), test::tol::kRoundoff);
  EXPECT_NEAR(s.eta(1), -2.0 + 0.1 * (sn * 0.5 - c * 0.2), test::tol::kRoundoff);
  EXPECT_NEAR(s.eta(2), -3.0 + 0.1 * 0.1, test::tol::kRoundoff);
  EXPECT_NEAR(s.eta(3), 0.3 + 0.1 * 0.05, test::tol::kRoundoff);
  EXPECT_NEAR(s.nu(0), 0.5 + 0.1 * (10 - 0.196 - (16 + 29.4 * 0.5) * 0.5) / 11.5,
              test::tol::kRoundoff);
  EXPECT_NEAR(s.nu(1), -0.2 + 0.1 * (5 - 11.5 * 0.5 * 0.05 + (17.8 + 28.3 * 0.2) * 0.2) / 19.6,
              test::tol::kRoundoff);
  EXPECT_NEAR(s.nu(2), 0.1 + 0.1 * (-2 - (25.6 + 26.8 * 0.1) * 0.1 + 2) / 19.6,
              test::tol::kRoundoff);
  EXPECT_NEAR(s.nu(3), 0.05 + 0.1 * (1 + 8.1 * 0.5 * 0.2 - (25.4 + 21.6 * 0.05) * 0.05) / 35.3,
              test::tol::kRoundoff);
  // The same numbers evaluated on paper (5 significant digits).
  EXPECT_NEAR(s.nu(0), 0.45177, test::tol::kQuoted5Decimals);
  EXPECT_NEAR(s.nu(1), -0.15202, test::tol::kQuoted5Decimals);
  EXPECT_NEAR(s.nu(2), 0.085571, test::tol::kQuoted6Decimals);
  EXPECT_NEAR(s.nu(3), 0.051377, test::tol::kQuoted6Decimals);

  // Steps 2..5: the scalar formulas above looped in Python, independent of this library:
  //   for k in range(5):
  //     c, s = cos(psi), sin(psi)
  //     x, y, z, psi = x + dt*(c*u - s*v), y + dt*(s*u + c*v), z + dt*w, psi + dt*r
  //     u, v, w, r = (u + dt*(tu + mv*v*r - (ku + kuu*abs(u))*u)/mu,
  //                   v + dt*(tv - mu*u*r - (kv + kvv*abs(v))*v)/mv,
  //                   w + dt*(tw - (kw + kww*abs(w))*w + B)/mw,
  //                   r + dt*(tr - (mv - mu)*u*v - (kr + krr*abs(r))*r)/Ir)
  // (all right-hand sides use the old values), printed with repr().
  for (int k = 2; k <= 5; ++k) step(model, s, tau);
  EXPECT_NEAR(s.eta(0), 1.2242414427407935, test::tol::kLongChain);
  EXPECT_NEAR(s.eta(1), -1.9891917140776636, test::tol::kLongChain);
  EXPECT_NEAR(s.eta(2), -2.9623675030400394, test::tol::kLongChain);
  EXPECT_NEAR(s.eta(3), 0.3256790913513739, test::tol::kLongChain);
  EXPECT_NEAR(s.nu(0), 0.38498234295996314, test::tol::kLongChain);
  EXPECT_NEAR(s.nu(1), -0.0143351824927311, test::tol::kLongChain);
  EXPECT_NEAR(s.nu(2), 0.046795310563275024, test::tol::kLongChain);
  EXPECT_NEAR(s.nu(3), 0.050901142025693416, test::tol::kLongChain);
}

}  // namespace
}  // namespace auvplan::dynamics
