#pragma once
// Time-domain vortex lattice for a propeller that turns, heaves and pitches in a given inflow
// (docs/models.md, "Vortex lattice, time domain"). The blades move rigidly with the
// pipeline's kinematics; at every step each blade sheds a row of vortex rings from its
// trailing edge (Kutta condition: the newest ring carries the trailing-edge ring's strength,
// implicitly, with its geometry taken from steady rotation), and every wake node is carried
// by the local inflow plus the mean axial induced velocity of the steady solution in the ship
// frame (with wake_alignment "force_free", the steady solution's induced velocity along its
// traced lines, by line and age), so a moving propeller leaves its wake where it was. Old wake rows are merged pairwise
// into coarser rows (the shed vorticity between them is spread to their ends) and dropped
// beyond wake_revolutions. Forces: Kutta-Joukowski on the bound segments with the local
// velocity (which carries the leading-edge suction), the unsteady term rho dGamma/dt A n, and
// the section drag of the ITTC 1978 friction line.
#include <vector>

#include "propwave/propeller/solver.hpp"
#include "propwave/propeller/vlm/lattice.hpp"
#include "propwave/propeller/vlm/steady.hpp"

namespace propwave::vlm {

struct UnsteadyOutput {
  SolverResult result;                          // history in the shaft frame + diagnostics
  std::vector<std::vector<double>> blade_thrust;  // per blade, per sample [N]
  std::vector<double> strip_radius;             // r of each strip [m]
  std::vector<double> strip_circulation_mean;   // key blade, averaged over the last revolution (sign as SteadyResult)
};

// 'steady' gives the wake's mean induced velocity (its u0 at the operating point) or, force-free,
// its traced lines.
UnsteadyOutput run_unsteady(const Lattice& L, const VlmSettings& s, const SolverRequest& rq,
                            const SteadyResult& steady);

}  // namespace propwave::vlm
