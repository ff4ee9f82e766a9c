#pragma once
// Linear deep-water regular head waves seen from a ship advancing at Vs (method.md step 1).
//
// Convention (method.md section 4): frame moving with the ship's mean speed, x forward,
// z up, z = 0 at the calm waterline, x = 0 at the ship's centre of gravity. Head waves travel
// towards -x. The elevation at the centre of gravity is zeta(t) = zeta_a sin(omega_e t), so
// at a point x it is zeta_a sin(omega_e t + k x).
#include <Eigen/Core>

namespace propwave {

struct RegularWave {
  double length_m = 0;         // lambda
  double height_m = 0;         // H
  double amplitude_m = 0;      // zeta_a = H / 2
  double wave_number = 0;      // k = 2 pi / lambda  [rad/m]
  double omega0 = 0;           // sqrt(g k)          [rad/s]
  double omega_e = 0;          // omega0 + k Vs      [rad/s] (head seas)
  double encounter_period_s = 0;
};

// Throws InputError for non-positive length, negative height, or non-finite values.
RegularWave head_wave(double length_m, double height_m, double ship_speed_mps, double g);

// zeta(x, t) at ship-frame position x [m].
double wave_elevation(const RegularWave& w, double x_m, double t_s);

// Orbital velocity of the incident wave (ship frame, m/s) at (x, z), z <= 0 below the calm
// waterline. From the potential phi = (zeta_a g / omega0) e^{kz} cos(omega_e t + k x)
// (deep water, Newman 1977 "Marine Hydrodynamics" sec. 6.2, rewritten in the ship frame).
Eigen::Vector3d orbital_velocity(const RegularWave& w, double x_m, double z_m, double t_s);

}  // namespace propwave
