#pragma once
// The stream the propeller sees, in the ship frame (method.md step 5): a uniform axial
// stream -V_A x (water flows aft at the advance speed) and, optionally, the incident wave's
// orbital velocity at the point (off by default, as in the source). A hull's wake field on top
// of it: kinematics/wake_field.hpp.
#include <Eigen/Core>
#include <optional>
#include <utility>

#include "propwave/waves/regular_wave.hpp"

namespace propwave {

class InflowField {
 public:
  virtual ~InflowField() = default;
  // Velocity of the water (ship frame, m/s) at ship-frame position p and time t.
  virtual Eigen::Vector3d velocity(const Eigen::Vector3d& p, double t) const = 0;
  // The velocity that carries a blade solver's shed wake from ship-frame position p at time t:
  // the stream itself unless a field says otherwise (kinematics/wake_field.hpp).
  virtual Eigen::Vector3d convection_velocity(const Eigen::Vector3d& p, double t) const { return velocity(p, t); }
};

// A uniform stream u everywhere (the oblique-inflow mode, tests).
class UniformStream final : public InflowField {
 public:
  explicit UniformStream(Eigen::Vector3d u) : u_(std::move(u)) {}
  Eigen::Vector3d velocity(const Eigen::Vector3d&, double) const override { return u_; }

 private:
  Eigen::Vector3d u_;
};

// Another stream plus a uniform velocity du (the surrogate's table points in a wake field: the
// field plus a crossflow). Holds a reference: 'base' must outlive it.
class ShiftedStream final : public InflowField {
 public:
  ShiftedStream(const InflowField& base, Eigen::Vector3d du) : base_(base), du_(std::move(du)) {}
  Eigen::Vector3d velocity(const Eigen::Vector3d& p, double t) const override { return base_.velocity(p, t) + du_; }
  Eigen::Vector3d convection_velocity(const Eigen::Vector3d& p, double t) const override {
    return base_.convection_velocity(p, t) + du_;
  }

 private:
  const InflowField& base_;
  Eigen::Vector3d du_;
};

class StreamWithWaves final : public InflowField {
 public:
  StreamWithWaves(double advance_speed_mps, std::optional<RegularWave> orbital)
      : V_A_(advance_speed_mps), wave_(std::move(orbital)) {}
  Eigen::Vector3d velocity(const Eigen::Vector3d& p, double t) const override {
    Eigen::Vector3d u(-V_A_, 0.0, 0.0);
    if (wave_) u += orbital_velocity(*wave_, p.x(), p.z(), t);
    return u;
  }
  double advance_speed() const { return V_A_; }

 private:
  double V_A_;
  std::optional<RegularWave> wave_;
};

}  // namespace propwave
