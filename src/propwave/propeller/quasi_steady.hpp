#pragma once
// Quasi-steady open-water model: at each instant, the calm-water open-water curve evaluated
// at the instantaneous advance ratio J(t) = V_ax(t) / (n D), where V_ax is the component of
// the water's velocity relative to the hub along the (pitched) shaft axis. It cannot see
// crossflow, blade-frequency loading or unsteady lift: it is the baseline that the blade
// solvers are compared with. Side forces and moments are zero by construction.
//
// Settings ([solver.settings]): none.
#include "propwave/propeller/solver.hpp"

namespace propwave {

class QuasiSteadySolver final : public PropellerSolver {
 public:
  explicit QuasiSteadySolver(const Settings& settings);
  std::string name() const override { return "quasi-steady"; }
  SolverResult run(const SolverRequest& request) const override;
};

}  // namespace propwave
