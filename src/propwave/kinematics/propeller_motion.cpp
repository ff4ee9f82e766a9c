#include "propwave/kinematics/propeller_motion.hpp"

#include <cmath>

#include "propwave/core/constants.hpp"

namespace propwave {

std::string to_string(PitchPivot p) { return p == PitchPivot::cg ? "cg" : "propeller"; }

double Harmonic::value(double t) const { return amplitude * std::sin(omega * t - phase); }
double Harmonic::rate(double t) const { return amplitude * omega * std::cos(omega * t - phase); }

Eigen::Matrix3d rotation_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

PropellerKinematics::PropellerKinematics(PropellerMotionSpec spec) : spec_(std::move(spec)) {}

PropellerState PropellerKinematics::at(double t) const {
  PropellerState s;
  s.t = t;
  s.heave_m = spec_.heave.value(t);
  s.pitch_rad = spec_.pitch.value(t);
  s.spin_rad = two_pi * spec_.n_rps * t;
  const double heave_rate = spec_.heave.rate(t);
  const double pitch_rate = spec_.pitch.rate(t);
  s.shaft_to_ship = rotation_y(s.pitch_rad);
  s.blade_to_ship = s.shaft_to_ship * rotation_x(spin_sign() * s.spin_rad);
  const Eigen::Vector3d pivot0 =
      spec_.pivot == PitchPivot::cg ? spec_.cg_position : spec_.hub_position;
  const Eigen::Vector3d pivot = pivot0 + Eigen::Vector3d(0, 0, s.heave_m);
  const Eigen::Vector3d arm = s.shaft_to_ship * (spec_.hub_position - pivot0);
  s.hub = pivot + arm;
  const Eigen::Vector3d pitch_omega(0, pitch_rate, 0);
  s.hub_velocity = Eigen::Vector3d(0, 0, heave_rate) + pitch_omega.cross(arm);
  s.omega = pitch_omega + s.shaft_axis() * (spin_sign() * two_pi * spec_.n_rps);
  return s;
}

}  // namespace propwave
