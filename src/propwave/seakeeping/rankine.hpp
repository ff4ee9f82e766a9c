#pragma once
// Heave and pitch in regular head waves at forward speed by a Rankine panel method: the hull's
// wetted surface and the calm free surface around it in flat panels, the Rankine source 1/r
// as the Green function, and the forward-speed free-surface condition of the uniform stream
// (the Neumann-Kelvin linearisation) imposed on the free-surface panels by upwind finite
// differences, which also supply the radiation condition (Nakos & Sclavounos 1990, "Ship
// motions by a three-dimensional Rankine panel method", 18th Symp. Naval Hydrodynamics).
// Unlike the encounter-frequency methods (panel_motions.hpp, strip_theory.hpp), the steady
// stream enters the free-surface and body conditions, so no speed terms are added afterwards.
//
// In the frame moving with the ship (x forward, z up, the stream -U x), Re{phi e^{i omega t}},
// omega the encounter frequency:
//   free surface z = 0:  (i omega - U d/dx)^2 phi + g phi_z = 0,
//   hull (n out of the hull):  d phi_k/dn = i omega n_k + U m_k per unit displacement of mode k,
//     m_3 = 0, m_5 = n_3 (pitch bow down; the uniform stream's m-terms, Ogilvie & Tuck 1969),
//   diffraction: d phi_7/dn = -d phi_0/dn,
//   pressure p = -rho (i omega - U d/dx) phi, and on the hull, by Tuck's theorem (waterline
//   integral dropped, as in STF 1970), F_j = rho int (i omega n_j - U m_j) phi dS, or (the
//   option 'pressure') rho int (i omega phi - U phi_x) n_j dS with phi_x from the panels.
// Boundary integral equation (Green's second identity, potential form, n into the fluid on
// every boundary, -z on the free surface, G = 1/r and its mirror y -> -y):
//   2 pi phi(x) - int phi dG/dn dS = - int dphi/dn G dS,
// with dphi/dn = -phi_z = (1/g) (i omega - U d/dx)^2 phi on the free surface. Upwind means
// from ahead (+x): d/dx and d2/dx2 along each row of panels from the cubic through the panel
// and the three ahead of it (Fornberg 1988 weights; d/dx corrected by -(dy/dx) d/dy where the
// rows follow the waterline); the disturbance is taken as zero beyond the domain's upstream
// edge. (The three-point formula, with d2/dx2 as d/dx twice, did not converge with the panel
// length: docs/validation.md.) This radiation condition holds for tau = U omega / g > 1/4, where
// no wave runs ahead of the ship; below it the method refuses. A damping zone (a beach,
// i omega -> i omega + nu(x, y)) in the outer part of the side and downstream extents
// absorbs the waves leaving the domain; at zero speed the beach runs round the whole edge and
// alone makes the waves outgoing (the zero-speed check against panel_motions.hpp).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "propwave/seakeeping/panel_motions.hpp"

namespace propwave {

struct RankineOptions {
  double upstream_L = 0.5;     // free surface ahead of the bow, in Lpp
  double downstream_L = 1.0;   // behind the stern
  double side_L = 1.0;         // from the centre plane out
  double dx_L = 0.025;         // free-surface panel length ahead of and behind the hull, in Lpp
  int rows = 20;               // panels across, from the waterline out (geometric growth)
  double beach_fraction = 0.3; // the outer fraction of the side and downstream extents that damps
  double beach_strength = 0.5; // the beach's largest nu, in omega_e
  // The hull forces: 'tuck', rho int (i omega n_j - U m_j) phi dS (Tuck's theorem, waterline
  // integral dropped, as STF); 'pressure', the linear pressure -rho (i omega - U d/dx) phi
  // integrated as it stands, d/dx on the hull by hull_x_derivative (no theorem, no term dropped).
  enum class Forces { tuck, pressure } forces = Forces::tuck;
  // The steady flow the hull's conditions are linearised about. 'uniform': the stream -U x
  // (Neumann-Kelvin; m_3 = 0, m_5 = U n_3). 'double_body': the stream round the hull and its
  // mirror image in the calm surface (double_body_flow below), whose velocity W enters the
  // m-terms of the body condition (Ogilvie & Tuck 1969: (m_1, m_2, m_3) = -(n . grad) W,
  // (m_4, m_5, m_6) = -(n . grad)(r x W)), the forces (Tuck's theorem with the same m_j, or
  // the pressure -rho (i omega + W . grad) phi; the incident wave's pressure on the hull
  // -rho (i omega + W . grad) phi_0 too) and, through its pressure
  // -rho/2 (|W|^2 - U^2), the restoring. The free-surface condition stays the uniform
  // stream's: this is the double body's effect on the hull alone, not the full double-body
  // linearisation of Nakos & Sclavounos (its free-surface terms are not built).
  // 'double_body_free_surface': the same and the double body's free-surface condition (Nakos &
  // Sclavounos 1990; W horizontal on z = 0, Phi_zz = -(W_x,x + W_y,y)):
  //   (i omega)^2 phi + 2 i omega W . grad phi + W_i W_j phi_ij + 2 (W . grad W) . grad phi
  //     - Phi_zz (i omega phi + W . grad phi) + g phi_z = 0,
  // the stream's (i omega - U d/dx)^2 phi + g phi_z = 0 where W = -U x; the steady potential
  // on the free surface from the same panels with the calm surface as a wall (rankine.cpp).
  enum class SteadyFlow { uniform, double_body, double_body_free_surface } steady_flow = SteadyFlow::uniform;
  // With the double body: whether its pressure enters the restoring (RankineResult::restoring);
  // off, only the m-terms act (a diagnostic that separates the two).
  bool steady_restoring = false;
};

// The free surface outside the waterline (y >= 0): columns between x boundaries (the hull's
// stations along it, dx_L ahead and behind), 'rows' panels across each column.
struct FreeSurfaceGrid {
  std::vector<wave_green::FlatPanel> panels;  // column-major: panel (c, r) at c * rows + r
  std::vector<double> x_bounds;                // columns' x boundaries, increasing
  int columns = 0, rows = 0;
  std::vector<double> row_slope;               // d y / d x of the panel's mid-row line
  std::vector<double> beach;                   // nu / nu_max per panel, 0 to 1
};
FreeSurfaceGrid make_free_surface_grid(const StripModel& model, const RankineOptions& options, bool beach_all_round);

// d/dx of a potential on the hull panels from its values phi and its normal derivative q:
// phi_x = G phi + h q (h elementwise). The tangential gradient by weighted least squares over
// each panel's nearest neighbours (8, more until they span both tangent directions) facing
// within 60 degrees of it, mirror images in the centre plane included, with the normal part
// of each offset taken out by q; so a linear potential is differentiated exactly.
struct HullXDerivative {
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
};
HullXDerivative hull_x_derivative(const PanelMesh& hull);

// The same fit as one operator per direction k = x, y, z for any field on the hull panels:
// the tangential gradient (grad_s f)_k = sum over images of parity * T[image][k] f + c[k] q.
// Images: 0 the panels themselves, 1 their mirrors in the centre plane (y -> -y), and with
// 'surface_images' (the double body, whose surface continues through z = 0) 2 their mirrors in
// the calm surface (z -> -z) and 3 both. The parity of a field under y -> -y (+1 symmetric,
// -1 antisymmetric, as n_y and W_y are) and under z -> -z (n_z, W_z odd on the double body)
// weighs each image; q is the field's normal derivative (nullptr when it is unknown: then the
// offsets' small normal parts stay in the fit). grad f = grad_s f + n q. With surface_images,
// slivers (under 1e-3 of the median panel area) are neither fitted (their gradient is 0) nor
// used in the other panels' fits.
struct HullGradient {
  std::array<std::array<Eigen::SparseMatrix<double>, 3>, 4> T;  // about ten entries a row
  std::array<Eigen::VectorXd, 3> c;
  bool surface_images = false;
  Eigen::VectorXd tangential(int k, const Eigen::VectorXd& f, int parity_y, int parity_z,
                             const Eigen::VectorXd* q = nullptr) const;
};
HullGradient hull_gradient(const PanelMesh& hull, bool surface_images = false);

// The double-body flow at speed U: the hull and its image in z = 0 (and both in the centre
// plane) in the stream -U x, Rankine sources, the same panels and integral equation as the
// unsteady problem; on each panel its velocity W (the stream included; W . n = 0), (n . grad) W
// from W's tangential gradient and the hull's curvature (for an irrotational W with W . n = 0:
// (n . grad) W = -S W - (div_s W) n, S_ab = d_a n_b the surface gradient of the normal, and
// d2 Phi / dn2 = -div_s W by Laplace's equation), the m-terms of heave and pitch (pitch bow down
// about the point at height zg: m_5 = -(n . grad)(z' W_x - x W_z)) and the pressure
// -rho/2 (|W|^2 - U^2) with its gradient.
struct DoubleBodyFlow {
  Eigen::MatrixXd velocity;            // n x 3
  Eigen::MatrixXd normal_derivative;   // n x 3, (n . grad) W
  Eigen::MatrixXd m;                   // n x 2, m_3 and m_5 (dimensional: they include U)
  Eigen::VectorXd pressure;            // Pa
  Eigen::MatrixXd pressure_gradient;   // n x 3, Pa/m
};
// 'gradient' from hull_gradient(hull, true).
DoubleBodyFlow double_body_flow(const PanelMesh& hull, const HullGradient& gradient, double speed_mps, double zg,
                                double rho);

struct RankineResult {
  RadiationCoefficients coefficients;  // with the forward speed in them, about the CG
  Eigen::Vector2cd excitation;         // heave, pitch per unit wave amplitude
  // The steady flow's pressure as the hull moves through it, added to the hydrostatic
  // restoring (zero for the uniform stream): C_jk = int [(xi_k . grad p) n_j + p dn_j^(k)] dS,
  // xi_3 = e_z, xi_5 = e_y x r' and dn_3^(5) = -n_x (the waterline's change left out, as in
  // Tuck's theorem).
  Eigen::Matrix2d restoring = Eigen::Matrix2d::Zero();
};
// The forward-speed radiation (heave, pitch) and diffraction problems at one encounter
// frequency. 'incident_wave_number' k > 0 adds the head wave's diffraction problem.
RankineResult rankine_solve(const StripModel& model, const PanelMesh& hull, const FreeSurfaceGrid& fs,
                            const RankineOptions& options, double omega_e, double speed_mps, double incident_wave_number,
                            const Water& water);

HeadSeaResponse head_sea_response_rankine(const StripModel& model, const PanelMesh& hull, const RankineOptions& options,
                                          double lambda_over_L, double speed_mps, const Water& water);

}  // namespace propwave
