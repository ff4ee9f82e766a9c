#pragma once
// Rigid-body motion of the propeller (method.md step 5): spin at n, heave and pitch at the
// encounter frequency, pitch about the propeller centre (the source) or about the ship's
// centre of gravity (adds the lever-arm heave -x_p theta and a small surge z_p theta).
//
// Frames (method.md section 4):
//  * ship frame: moves with the ship's mean speed; x forward, y to port, z up; origin at the
//    centre of gravity's longitudinal position, on the calm waterline.
//  * shaft frame: origin at the hub centre, x along the shaft pointing forward; it heaves and
//    pitches with the ship but does not spin. shaft_to_ship = R_y(theta).
//  * blade frame: the shaft frame turned by the spin angle psi about its x axis;
//    blade_to_ship = R_y(theta) R_x(s psi), s = +1 for a right-handed propeller (clockwise
//    seen from behind, looking forward = positive rotation about +x).
// Pitch theta is positive bow down = positive rotation about +y (right-handed, y to port).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace propwave {

enum class PitchPivot { propeller, cg };
enum class RotationSense { right_handed, left_handed };

std::string to_string(PitchPivot p);

// x(t) = amplitude * sin(omega t - phase). 'phase' is what is subtracted: the lag in
// method.md's convention, or minus the printed phase when the source's "+phi" form is used.
struct Harmonic {
  double amplitude = 0;
  double phase = 0;
  double omega = 0;
  double value(double t) const;
  double rate(double t) const;
};

struct PropellerMotionSpec {
  Eigen::Vector3d hub_position{0, 0, 0};  // mean hub centre in the ship frame [m]
  Eigen::Vector3d cg_position{0, 0, 0};   // centre of gravity in the ship frame [m]
  PitchPivot pivot = PitchPivot::propeller;
  Harmonic heave;  // of the pivot point (cg or hub), positive up [m]
  Harmonic pitch;  // bow down positive [rad]
  double n_rps = 0;
  RotationSense sense = RotationSense::right_handed;
};

struct PropellerState {
  double t = 0;
  double heave_m = 0;        // pivot heave z(t)
  double pitch_rad = 0;      // theta(t)
  double spin_rad = 0;       // psi(t) = 2 pi n t (always positive; sense applied in R)
  Eigen::Vector3d hub{0, 0, 0};           // hub centre, ship frame
  Eigen::Vector3d hub_velocity{0, 0, 0};  // ship frame
  Eigen::Vector3d omega{0, 0, 0};         // angular velocity, ship frame
  Eigen::Matrix3d shaft_to_ship = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d blade_to_ship = Eigen::Matrix3d::Identity();

  Eigen::Vector3d shaft_axis() const { return shaft_to_ship.col(0); }
  // A point fixed in the blade frame, in the ship frame.
  Eigen::Vector3d position_of(const Eigen::Vector3d& p_blade) const {
    return hub + blade_to_ship * p_blade;
  }
  // Velocity of the body point now at ship-frame position p.
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& p_ship) const {
    return hub_velocity + omega.cross(p_ship - hub);
  }
};

class PropellerKinematics {
 public:
  explicit PropellerKinematics(PropellerMotionSpec spec);
  PropellerState at(double t) const;
  const PropellerMotionSpec& spec() const { return spec_; }
  double spin_sign() const { return spec_.sense == RotationSense::right_handed ? 1.0 : -1.0; }

 private:
  PropellerMotionSpec spec_;
};

Eigen::Matrix3d rotation_y(double angle);
Eigen::Matrix3d rotation_x(double angle);

}  // namespace propwave
