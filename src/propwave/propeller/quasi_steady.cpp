#include "propwave/propeller/quasi_steady.hpp"

#include <algorithm>
#include <cmath>

#include "propwave/core/error.hpp"

namespace propwave {

QuasiSteadySolver::QuasiSteadySolver(const Settings& settings) { settings.finish(); }

SolverResult QuasiSteadySolver::run(const SolverRequest& rq) const {
  const auto& prop = rq.propeller;
  const double n = rq.n_rps, D = prop.diameter_m, rho = rq.water.density_kgpm3;
  const double s = prop.sense == RotationSense::right_handed ? 1.0 : -1.0;
  const std::size_t steps = rq.time.steps();
  SolverResult out;
  auto& h = out.history;
  h.t.reserve(steps + 1);
  std::size_t outside = 0;
  double J_lo = 1e300, J_hi = -1e300;
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = std::min(static_cast<double>(i) * rq.time.dt_s, rq.time.t_end_s);
    const PropellerState st = rq.kinematics.at(t);
    const Eigen::Vector3d rel = rq.inflow.velocity(st.hub, t) - st.hub_velocity;
    const double V_ax = -rel.dot(st.shaft_axis());  // water arrives from ahead: V_ax > 0
    const double J = V_ax / (n * D);
    if (!prop.open_water.contains(J)) ++outside;
    J_lo = std::min(J_lo, J);
    J_hi = std::max(J_hi, J);
    const double T = prop.open_water.KT(J) * rho * n * n * std::pow(D, 4);
    const double Q = prop.open_water.KQ(J) * rho * n * n * std::pow(D, 5);
    if (!std::isfinite(T) || !std::isfinite(Q))
      throw NumericalError("quasi-steady: non-finite force at t = " + std::to_string(t));
    h.t.push_back(t);
    h.force.emplace_back(T, 0.0, 0.0);
    h.moment.emplace_back(-s * Q, 0.0, 0.0);
  }
  out.diagnostics["J_inst_min"] = J_lo;
  out.diagnostics["J_inst_max"] = J_hi;
  out.diagnostics["samples_outside_open_water_table"] = static_cast<double>(outside);
  if (outside > 0)
    out.warnings.push_back("instantaneous J left the open-water table's range in " +
                           std::to_string(outside) + " samples (linear extrapolation used)");
  return out;
}

}  // namespace propwave
