#pragma once
// The 'ideal' self-propulsion rotation rate (method.md step 4): constant t and w,
//   (1 - t) T = R,  T = K_T(J) rho n^2 D^4,  J = V_A / (n D),  V_A = (1 - w) Vs.
// Eliminating n = V_A / (J D) gives K_T(J) / J^2 = R / ((1 - t) rho V_A^2 D^2), whose left
// side falls monotonically with J for a decreasing K_T, so the root is unique and is
// bracketed by the open-water table's range.
#include "propwave/propeller/open_water_curve.hpp"

namespace propwave {

struct SelfPropulsionInput {
  double resistance_N = 0;     // R (total, in waves)
  double thrust_deduction = 0; // t
  double wake_fraction = 0;    // w
  double ship_speed_mps = 0;   // Vs
  double diameter_m = 0;       // D
  double density_kgpm3 = 0;    // rho
};

struct SelfPropulsionPoint {
  double thrust_required_N = 0;  // T = R / (1 - t)
  double advance_speed_mps = 0;  // V_A
  double J = 0;
  double n_rps = 0;              // rev/s
  double KT = 0;
  double KQ = 0;
  double torque_Nm = 0;
};

// Throws InputError when no J inside the open-water table balances the resistance.
SelfPropulsionPoint solve_self_propulsion(const OpenWaterCurve& curve,
                                          const SelfPropulsionInput& in);

}  // namespace propwave
