// Tests of VehicleParams validation and the integrator enum strings.

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>

#include "auvplan/dynamics/vehicle_model.hpp"

namespace auvplan::dynamics {
namespace {

TEST(VehicleParams, DefaultsAreTableIIAndValid) {
  const VehicleParams p;
  EXPECT_TRUE(validate(p).empty()) << format_issues(validate(p));
  EXPECT_EQ(p.m_u, 11.5);
  EXPECT_EQ(p.m_v, 19.6);
  EXPECT_EQ(p.m_w, 19.6);
  EXPECT_EQ(p.i_r, 35.3);
  EXPECT_EQ(p.k_u, 16.0);
  EXPECT_EQ(p.k_v, 17.8);
  EXPECT_EQ(p.k_w, 25.6);
  EXPECT_EQ(p.k_r, 25.4);
  EXPECT_EQ(p.k_uu, 29.4);
  EXPECT_EQ(p.k_vv, 28.3);
  EXPECT_EQ(p.k_ww, 26.8);
  EXPECT_EQ(p.k_rr, 21.6);
  EXPECT_EQ(p.net_buoyancy, 0.0);
  EXPECT_EQ(p.dt, 0.1);
  EXPECT_EQ(p.integrator, Integrator::euler);
}

TEST(VehicleParams, ValidateCollectsEveryProblemWithItsPath) {
  VehicleParams p;
  p.m_u = 0.0;
  p.m_v = -1.0;
  p.m_w = std::numeric_limits<double>::quiet_NaN();
  p.i_r = -35.3;
  p.k_u = -0.1;
  p.k_rr = -2.0;
  p.net_buoyancy = std::numeric_limits<double>::infinity();
  p.dt = 1.5;
  const Issues issues = validate(p);
  std::set<std::string> paths;
  for (const Issue& i : issues) paths.insert(i.path);
  const std::set<std::string> expected = {"vehicle.m_u",          "vehicle.m_v", "vehicle.m_w",
                                          "vehicle.i_r",          "vehicle.k_u", "vehicle.k_rr",
                                          "vehicle.net_buoyancy", "vehicle.dt"};
  EXPECT_EQ(paths, expected) << format_issues(issues);
  EXPECT_EQ(issues.size(), expected.size());
  for (const Issue& i : issues)
    if (i.path == "vehicle.m_v") {
      EXPECT_EQ(i.message, "must be > 0, got -1");
    }
}

TEST(VehicleParams, DtBounds) {
  VehicleParams p;
  for (double dt : {0.0, -0.1, 1.0000001, std::numeric_limits<double>::quiet_NaN()}) {
    p.dt = dt;
    ASSERT_EQ(validate(p).size(), 1u) << dt;
    EXPECT_EQ(validate(p)[0].path, "vehicle.dt");
  }
  for (double dt : {1e-6, 0.1, 1.0}) {
    p.dt = dt;
    EXPECT_TRUE(validate(p).empty()) << dt;
  }
}

TEST(VehicleParams, ZeroDampingIsAllowed) {
  VehicleParams p;
  p.k_u = p.k_v = p.k_w = p.k_r = 0.0;
  p.k_uu = p.k_vv = p.k_ww = p.k_rr = 0.0;
  EXPECT_TRUE(validate(p).empty());
}

TEST(VehicleModel, ConstructorThrowsConfigErrorNamingThePath) {
  VehicleParams p;
  p.m_w = -3.0;
  try {
    const VehicleModel model(p);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.m_w: must be > 0, got -3"), std::string::npos)
        << e.what();
  }
}

TEST(Integrator, StringsRoundTrip) {
  for (Integrator i : {Integrator::euler, Integrator::rk4}) {
    Integrator parsed = i == Integrator::euler ? Integrator::rk4 : Integrator::euler;
    ASSERT_TRUE(parse_integrator(to_string(i), parsed));
    EXPECT_EQ(parsed, i);
  }
  EXPECT_EQ(to_string(Integrator::euler), "euler");
  EXPECT_EQ(to_string(Integrator::rk4), "rk4");
  Integrator untouched = Integrator::rk4;
  EXPECT_FALSE(parse_integrator("RK4", untouched));
  EXPECT_FALSE(parse_integrator("", untouched));
  EXPECT_EQ(untouched, Integrator::rk4);
}

}  // namespace
}  // namespace auvplan::dynamics
