#include "auvplan/dynamics/vehicle_params.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::dynamics {

std::string to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::euler:
      return "euler";
    case Integrator::rk4:
      return "rk4";
  }
  return "unknown";
}

bool parse_integrator(const std::string& text, Integrator& out) {
  if (text == "euler") {
    out = Integrator::euler;
    return true;
  }
  if (text == "rk4") {
    out = Integrator::rk4;
    return true;
  }
  return false;
}

Issues validate(const VehicleParams& params) {
  Issues issues;
  const IssueSink sink(issues, "vehicle");

  // Inertia must be positive or M^-1 in eq. (6) does not exist.
  sink.positive("m_u", params.m_u);
  sink.positive("m_v", params.m_v);
  sink.positive("m_w", params.m_w);
  sink.positive("i_r", params.i_r);

  // Negative damping would inject energy.
  sink.non_negative("k_u", params.k_u);
  sink.non_negative("k_v", params.k_v);
  sink.non_negative("k_w", params.k_w);
  sink.non_negative("k_r", params.k_r);
  sink.non_negative("k_uu", params.k_uu);
  sink.non_negative("k_vv", params.k_vv);
  sink.non_negative("k_ww", params.k_ww);
  sink.non_negative("k_rr", params.k_rr);

  sink.finite("net_buoyancy", params.net_buoyancy);

  // Above 1 s the explicit step is far outside any stable, meaningful range for this vehicle.
  if (!(std::isfinite(params.dt) && params.dt > 0.0 && params.dt <= 1.0))
    sink.add("dt", "must be in (0, 1] s, got " + IssueSink::num(params.dt));

  if (params.integrator != Integrator::euler && params.integrator != Integrator::rk4)
    sink.add("integrator", "must be euler or rk4, got enum value " +
                               std::to_string(static_cast<int>(params.integrator)));
  return issues;
}

}  // namespace auvplan::dynamics
