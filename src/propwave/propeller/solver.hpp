#pragma once
// The one interface every propeller model sits behind (method.md step 6). A solver gets the
// propeller, its prescribed rigid-body motion, the inflow and a time grid, and returns the
// force and moment history in the shaft frame. Solvers are chosen by name in the case file
// (see make_solver).
//
// Output convention: force and moment on the propeller (blades + hub) from the water,
// moment about the hub centre, both in the shaft frame (x forward along the shaft, y port
// at zero pitch, z up). Thrust T = F_x. Torque Q is the torque the shaft must deliver:
// Q = -s M_x with s = +1 for right-handed, so Q > 0 in normal operation.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "propwave/core/settings.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/kinematics/inflow.hpp"
#include "propwave/kinematics/propeller_motion.hpp"
#include "propwave/propeller/open_water_curve.hpp"

namespace propwave {

class PropellerGeometry;
class WakeField;

struct PropellerModel {
  std::string name;
  double diameter_m = 0;
  int blades = 0;
  double pitch_ratio = 0;  // P/D at 0.7 R, informative
  RotationSense sense = RotationSense::right_handed;
  OpenWaterCurve open_water;  // calm-water curve of the real propeller
  std::shared_ptr<const PropellerGeometry> geometry;  // blade geometry, for blade solvers
};

// A model for the blade solvers from a blade geometry alone (name, D, Z, P/D at 0.7 R and
// rotation from the geometry; no open-water curve).
PropellerModel blade_model(std::shared_ptr<const PropellerGeometry> geometry);

struct TimeGrid {
  double t_end_s = 0;
  double dt_s = 0;
  std::size_t steps() const;  // number of intervals; samples = steps() + 1
};

struct SolverRequest {
  const PropellerModel& propeller;
  const PropellerKinematics& kinematics;
  const InflowField& inflow;
  Water water;
  double n_rps = 0;
  double advance_speed_mps = 0;  // nominal V_A, for J
  TimeGrid time;
};

struct ForceHistory {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> force;   // shaft frame [N]
  std::vector<Eigen::Vector3d> moment;  // shaft frame, about hub [N m]
  // Each blade's thrust (its force along the shaft axis) [N], per blade, per sample; empty
  // when the solver has no blades (quasi-steady, surrogate, RANS).
  std::vector<std::vector<double>> blade_thrust;
  std::vector<double> thrust() const;
  std::vector<double> torque(RotationSense sense) const;
};

struct SolverResult {
  ForceHistory history;
  std::map<std::string, double> diagnostics;  // solver-specific numbers worth recording
  std::vector<std::string> warnings;
};

// A table a solver prepared that a user may want to read (the surrogate's), for a CSV file
// 'name'.csv in the study's folder: column names (with their frame) and rows of numbers.
struct SolverTable {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

class PropellerSolver {
 public:
  virtual ~PropellerSolver() = default;
  virtual std::string name() const = 0;
  virtual SolverResult run(const SolverRequest& request) const = 0;
  virtual std::vector<SolverTable> tables() const { return {}; }
};

// A hull's wake field at the disc, for a solver that prepares something in it: the surrogate
// builds its table in the field. The time-domain lattice needs none (it reads the field from
// the request's inflow, kinematics/wake_field.hpp's HullWakeStream).
struct SolverWake {
  std::shared_ptr<const WakeField> field;
  double hub_ratio = 0;  // the blades' annulus starts here
};

// Known solver names, for --help and error messages.
std::vector<std::string> solver_names();
// Builds the named solver for this propeller (a blade solver prepares its lattice, the
// surrogate its table, in 'wake' when one is given). Throws InputError naming
// settings.origin() for an unknown name, a bad setting or a propeller the solver cannot use.
std::unique_ptr<PropellerSolver> make_solver(const std::string& name, const Settings& settings,
                                             const PropellerModel& propeller, const SolverWake* wake = nullptr);
// Checks the name and the settings without building anything.
void check_solver(const std::string& name, const Settings& settings);

}  // namespace propwave
