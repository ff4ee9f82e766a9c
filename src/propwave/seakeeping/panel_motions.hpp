#pragma once
// Heave and pitch in regular head waves by a three-dimensional panel method: the hull's wetted
// surface in flat panels, the zero-speed radiation and diffraction problems solved with the
// deep-water free-surface Green function (wave_green.hpp) at the encounter frequency, and
// forward speed brought in as strip theory does it, by Salvesen, Tuck & Faltinsen's (1970)
// speed terms on the zero-speed coefficients and their U d/dx term on the diffraction force.
// This is the "encounter-frequency" approach of the usual 3-D seakeeping codes (AQWA, for
// one, with which the source computed its motions). docs/models.md has the formulation.
//
// Boundary integral equation (Green's second identity, potential form; n out of the hull,
// into the fluid):  2 pi phi(x) - int_S phi dG/dn_xi dS = - int_S dphi/dn G dS,
// with constant phi and dphi/dn on each panel, collocated at the panel centroids. The hull is
// symmetric about its centre plane and head-sea heave and pitch are symmetric, so only the
// half with y >= 0 is panelled; the other half enters through mirror images.
//
// Frames, time and phases: strip_theory.hpp (x forward from the CG, z up from the calm
// waterline, heave up, pitch bow down, Re{X e^{i omega_e t}}).
#include <Eigen/Core>
#include <vector>

#include "propwave/seakeeping/strip_theory.hpp"
#include "propwave/seakeeping/wave_green.hpp"

namespace propwave {

struct PanelOptions {
  int girth_panels = 12;   // panels around each half section, keel to waterline
  // The frequency of the diffraction problem (strip_theory.hpp's DiffractionFrequency):
  // 'encounter', as the 3-D codes' encounter-frequency approach does it, by default.
  DiffractionFrequency diffraction = DiffractionFrequency::encounter;
  // Remove the irregular frequencies by the extended condition on the interior free surface
  // (make_panel_mesh's lid points); off, waves near the first one are refused instead.
  bool remove_irregular_frequencies = true;
  // The free surface: the zero-speed Green function with STF's speed terms (this file), or
  // the forward-speed Rankine panel method of rankine.hpp (FreeSurface::rankine, its own
  // options in RankineSetup).
  enum class FreeSurface { green_function, rankine } free_surface = FreeSurface::green_function;
};

// The half hull's panels (y >= 0), normals out of the hull, coordinates x from the CG,
// z from the calm waterline. Each station's submerged contour (its lobes joined) is
// resampled at 'girth_panels' + 1 points, cosine-spaced in arc length; neighbouring stations
// are joined by quadrilaterals; the first and last wetted stations are closed by flat caps.
struct PanelMesh {
  std::vector<wave_green::FlatPanel> panels;
  double wetted_area_m2 = 0;  // both halves
  double volume_m3 = 0;       // both halves, by the divergence theorem (a check on the mesh)
  // The first irregular wave number of the hull, estimated from the box of its waterline
  // length L, beam B and draft T: K = k coth(k T), k^2 = (pi/L)^2 + (pi/B)^2 (the lowest
  // interior Dirichlet mode; John 1950). Source and potential methods fail near it.
  double irregular_wave_number = 0;
  // Points of the interior free surface (z = 0 inside the waterline, y > 0) where the
  // extended boundary condition removes the irregular frequencies (panel_potentials); none:
  // no removal.
  std::vector<Eigen::Vector3d> lid_points;
  double median_panel_diameter_m = 0;
};
// The highest frequency the mesh resolves: a radiated wave 2 pi g / omega^2 at least three
// median panel diameters long (the KCS model, 12 girth panels: 13.5 rad/s). InputError above
// it, from panel_radiation (naming omega) and head_sea_response_panel (naming lambda/L).
double panel_max_frequency(const PanelMesh& mesh, double g);
// 'lid': with the interior free-surface points that remove the irregular frequencies.
PanelMesh make_panel_mesh(const StripModel& model, int girth_panels, bool lid = true);
// A mesh from panels given directly (tests: a hemisphere); only the half with y >= 0.
PanelMesh make_panel_mesh(std::vector<wave_green::FlatPanel> half, std::vector<Eigen::Vector3d> lid_points = {});

// Heave and pitch normals per panel (columns 0, 1): n_3 = n_z, n_5 = (z - zg) n_x - x n_z (pitch
// bow down about the point at height zg above the origin).
Eigen::MatrixXd mode_normals(const PanelMesh& mesh, double zg);

// Zero-speed potentials on the half mesh for several normal-velocity distributions at once
// (columns of 'normal_velocity', one value per panel), at wave number K = omega^2 / g.
// K = infinity: the high-frequency limit (phi = 0 on the free surface); K = 0: the
// low-frequency limit (a rigid free surface).
Eigen::MatrixXcd panel_potentials(const PanelMesh& mesh, double K, const Eigen::MatrixXcd& normal_velocity);

// Zero-speed heave/pitch added mass and damping at omega (both halves), about the origin
// of the mesh's frame (pitch about y at height zg): [0] heave, [1] pitch.
RadiationCoefficients panel_radiation(const PanelMesh& mesh, double omega, double g, double rho, double zg);

// Without lid points, throws InputError when omega_e exceeds 0.95 of the mesh's first
// irregular frequency.
HeadSeaResponse head_sea_response_panel(const StripModel& model, const PanelMesh& mesh,
                                        const PanelOptions& options, double lambda_over_L,
                                        double speed_mps, const Water& water);

}  // namespace propwave
