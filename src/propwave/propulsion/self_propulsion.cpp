#include "propwave/propulsion/self_propulsion.hpp"

#include <cmath>
#include <sstream>

#include "propwave/core/error.hpp"
#include "propwave/core/roots.hpp"

namespace propwave {

SelfPropulsionPoint solve_self_propulsion(const OpenWaterCurve& curve,
                                          const SelfPropulsionInput& in) {
  if (!(in.thrust_deduction < 1.0) || !(in.wake_fraction < 1.0))
    throw InputError("self-propulsion", "t, w", "", "thrust deduction and wake fraction below 1");
  SelfPropulsionPoint p;
  p.thrust_required_N = in.resistance_N / (1.0 - in.thrust_deduction);
  p.advance_speed_mps = (1.0 - in.wake_fraction) * in.ship_speed_mps;
  const double VA = p.advance_speed_mps, D = in.diameter_m;
  const double target = p.thrust_required_N / (in.density_kgpm3 * VA * VA * D * D);
  auto f = [&](double J) { return curve.KT(J) - target * J * J; };
  const double a = curve.J_min(), b = curve.J_max();
  if (!(f(a) > 0.0 && f(b) < 0.0)) {
    std::ostringstream s;
    s << "K_T(J)/J^2 = " << target << " for some J in the open-water table's range [" << a
      << ", " << b << "] (the table gives " << curve.KT(a) / (a * a) << " to "
      << curve.KT(b) / (b * b) << "); extend the open-water table";
    std::ostringstream v;
    v << "R = " << in.resistance_N << " N, T_req = " << p.thrust_required_N << " N";
    throw InputError(curve.origin(), "self-propulsion balance", v.str(), s.str());
  }
  p.J = brent_root(f, a, b, 1e-13).x;
  p.n_rps = VA / (p.J * D);
  p.KT = curve.KT(p.J);
  p.KQ = curve.KQ(p.J);
  p.torque_Nm = p.KQ * in.density_kgpm3 * p.n_rps * p.n_rps * std::pow(D, 5);
  return p;
}

}  // namespace propwave
