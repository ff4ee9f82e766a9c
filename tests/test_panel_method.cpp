// The 3-D panel method: Gauss-Legendre rules, the free-surface Green function, the flat-panel integrals, a floating
// hemisphere against exact limits and the Haskind relation, and the KCS against strip theory
// and the source's 3-D table.
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/core/quadrature.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/io/hull_io.hpp"
#include "propwave/seakeeping/panel_motions.hpp"
#include "propwave/seakeeping/strip_sources.hpp"
#include "propwave/seakeeping/strip_theory.hpp"
#include "test_support.hpp"

using namespace propwave;
using namespace propwave::test;
using wave_green::FlatPanel;

namespace {
// F(h, v), dF/dh, dF/dv by adaptive quadrature of the PV integral's closed form in mpmath
// 1.2 (30 digits; dF/dh by numerical differentiation), computed outside the project:
// F = -(pi/2) e^v (H0 + Y0) - int_v^0 e^{v-t} (h^2 + t^2)^{-1/2} dt, itself checked there
// against the PV integral done directly (to 1e-12 at (1.3, -0.5) and (0.2, -1.5)).
struct HavelockRef {
  double h, v, F, Fh, Fv;
};
const HavelockRef havelock_table[] = {
    {1.3, -0.5, -1.217889172431, -0.608720054229874, -0.499931013813258},
    {0.05, -0.02, 2.61242134398967, -13.3205265847072, 21.1819551616949},
    {0.002, -1.2, -0.735544853487975, -0.000792231294947044, 0.0977873224403621},
    {8.0, -0.3, -0.643911703422209, -0.352694284604307, -0.518999501458561},
    {25.0, -2.0, 0.0141661269956152, -0.0404269912797179, 0.0540387381370602},
    {3.0, 0.0, -1.49407260049409, 1.11238175807361, -1.16073926716076},
    {0.5, -4.0, -0.356604205490203, 0.0118178172552304, -0.108534736311786}};

// Points of the hemisphere's interior free surface (z = 0, r < 1, y > 0): 'rings' rings out to
// r = 0.95, about as many points on each as fit at the rings' spacing.
std::vector<Eigen::Vector3d> hemisphere_lid(int rings) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < rings; ++i) {
    const double r = 0.95 * (i + 0.5) / rings;
    const int n = std::max(1, static_cast<int>(std::lround(pi * r * rings / 0.95)));
    for (int j = 0; j < n; ++j) v.emplace_back(r * std::cos(pi * (j + 0.5) / n), r * std::sin(pi * (j + 0.5) / n), 0.0);
  }
  return v;
}

// Hulme (1982), J. Fluid Mech. 121, table 1: floating hemisphere in heave, mu = A33 / (rho V)
// and nu = B33 / (rho V omega), V = 2/3 pi a^3, against Ka (a public transcription of the
// table, as carried in the tests of open panel codes).
struct HulmeHeave {
  double Ka, mu, nu;
};
constexpr HulmeHeave hulme_heave[] = {{1.0, 0.4284, 0.2484}, {2.0, 0.3884, 0.1031}, {2.5, 0.3988, 0.0674}, {3.0, 0.4111, 0.0452}};

const StripModel& kcs_model() { return kcs_offsets_model(); }
const PanelMesh& kcs_mesh() {
  static const PanelMesh m = make_panel_mesh(kcs_model(), 12);
  return m;
}
}  // namespace

TEST(WaveGreen, StruveFunctionsMatchReferenceValues) {
  // mpmath 1.2 struveh, 16 digits
  const double ref[][3] = {{0.5, 0.3095559145837547, 0.05217374424234107}, {5.0, -0.1852168157766849, 0.8078119457940644},
                           {15.0, 0.2477238309811512, 0.660487298511966},  {19.9, 0.07767398640881139, 0.4664325736707361},
                           {20.1, 0.1104064716482421, 0.4805582448640085}, {40.0, 0.1418420192876646, 0.6312234147117645}};
  for (const auto& r : ref) {
    EXPECT_NEAR(wave_green::struve_h0(r[0]), r[1], 1e-9) << r[0];
    EXPECT_NEAR(wave_green::struve_h1(r[0]), r[2], 1e-9) << r[0];
  }
}

TEST(WaveGreen, HavelockIntegralMatchesQuadrature) {
  for (const auto& r : havelock_table) {
    const auto f = wave_green::havelock_pv(r.h, r.v);
    EXPECT_NEAR(f.F, r.F, 1e-9) << r.h << " " << r.v;
    EXPECT_NEAR(f.dF_dh, r.Fh, 1e-6 * (1 + std::abs(r.Fh))) << r.h << " " << r.v;
    EXPECT_NEAR(f.dF_dv, r.Fv, 1e-9) << r.h << " " << r.v;
  }
  // On the vertical through the source: -e^v Ei(-v)
  EXPECT_NEAR(wave_green::havelock_pv(0.0, -0.7).F, -std::exp(-0.7) * std::expint(0.7), 1e-14);
}

TEST(WaveGreen, FlatPanelIntegralsMatchMidpointQuadrature) {
  const FlatPanel p = wave_green::make_flat_panel({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  ASSERT_NEAR(p.area, 1.0, 1e-14);
  ASSERT_NEAR(p.normal.z(), 1.0, 1e-14);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.3, 0.4, 0.2), Eigen::Vector3d(1.7, -0.4, -0.3)}) {
    const int n = 400;
    double s = 0, d = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d r = x - Eigen::Vector3d((i + 0.5) / n, (j + 0.5) / n, 0.0);
        const double l = r.norm();
        s += 1.0 / (l * n * n);
        d += r.z() / (l * l * l * n * n);
      }
    EXPECT_NEAR(wave_green::source_integral(p, x), s, 1e-4 * s);
    EXPECT_NEAR(wave_green::solid_angle(p, x), d, 1e-4 * std::abs(d) + 1e-6);
  }
  // Just above the middle the solid angle tends to 2 pi, just below to -2 pi.
  EXPECT_NEAR(wave_green::solid_angle(p, Eigen::Vector3d(0.5, 0.5, 1e-9)), two_pi, 1e-6);
  EXPECT_NEAR(wave_green::solid_angle(p, Eigen::Vector3d(0.5, 0.5, -1e-9)), -two_pi, 1e-6);
}

// A floating hemisphere in heave: mu = A33 / (rho 2/3 pi a^3). Exact limits: 0.5 at infinite
// frequency (the double body of a sphere: half its added mass), 0.8310 at zero frequency
// (Hulme 1982, J. Fluid Mech. 121, table 1).
TEST(PanelMethod, HemisphereHeaveAddedMassLimits) {
  const PanelMesh mesh = make_panel_mesh(half_hemisphere(12));
  const double V = 2.0 / 3.0 * pi;
  EXPECT_NEAR(mesh.volume_m3 / V, 1.0, 0.01);
  const double mu_inf = panel_radiation(mesh, infinite_frequency, 9.81, 1.0, 0.0).added_mass(0, 0) / V;
  const double mu_0 = panel_radiation(mesh, 0.0, 9.81, 1.0, 0.0).added_mass(0, 0) / V;
  EXPECT_NEAR(mu_inf, 0.5, 0.01);
  EXPECT_NEAR(mu_0, 0.8310, 0.01);
  // With the wave Green function the added mass lies between, the damping is positive.
  const auto r = panel_radiation(mesh, std::sqrt(9.81 * 1.0), 9.81, 1.0, 0.0);
  EXPECT_GT(r.damping(0, 0), 0.0);
}

// The energy (Haskind) relation in deep water, axisymmetric heave: B33 = omega k |X3|^2 /
// (2 rho g^2) (Newman 1977, Marine Hydrodynamics, eq. 6.171 with X independent of heading),
// with X3 the Froude-Krylov plus diffraction force solved directly. A check of the Green
// function's wave part against its radiating part.
TEST(PanelMethod, HemisphereDampingMatchesTheExcitationByHaskind) {
  const PanelMesh mesh = make_panel_mesh(half_hemisphere(10));
  const double g = 9.81, rho = 1000, k = 1.0, w = std::sqrt(g * k);
  const auto rad = panel_radiation(mesh, w, g, rho, 0.0);
  const Eigen::Index n = static_cast<Eigen::Index>(mesh.panels.size());
  Eigen::MatrixXcd q(n, 1);
  const std::complex<double> I(0, 1);
  std::complex<double> X = 0;
  std::vector<std::complex<double>> e(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& p = mesh.panels[static_cast<std::size_t>(i)];
    e[static_cast<std::size_t>(i)] = std::exp(k * p.centroid.z() + I * k * p.centroid.x());
    q(i, 0) = -w * e[static_cast<std::size_t>(i)] * (p.normal.z() + I * p.normal.x());
    X += I * rho * g * e[static_cast<std::size_t>(i)] * p.normal.z() * 2.0 * p.area;
  }
  const Eigen::MatrixXcd phi = panel_potentials(mesh, k, q);
  for (Eigen::Index i = 0; i < n; ++i)
    X += I * rho * w * phi(i, 0) * mesh.panels[static_cast<std::size_t>(i)].normal.z() * 2.0 *
         mesh.panels[static_cast<std::size_t>(i)].area;
  EXPECT_NEAR(rad.damping(0, 0) / (w * k * std::norm(X) / (2 * rho * g * g)), 1.0, 0.01);
}

// With the extended condition on the interior free surface (Ohmatsu 1975), the hemisphere's
// coefficients follow Hulme's through its first irregular frequency (Ka about 2.6): measured
// with 512 panels and 101 lid points, mu within 0.4 % and nu within 1.3 %.
TEST(PanelMethod, HemisphereWithTheLidAgreesWithHulmeAcrossTheIrregularFrequency) {
  const PanelMesh mesh = make_panel_mesh(half_hemisphere(16), hemisphere_lid(8));
  const double V = 2.0 / 3.0 * pi, g = 9.81;
  for (const auto& h : hulme_heave) {
    if (h.Ka < 2.0) continue;
    const double w = std::sqrt(g * h.Ka);
    const auto r = panel_radiation(mesh, w, g, 1.0, 0.0);
    EXPECT_NEAR(r.added_mass(0, 0) / V / h.mu, 1.0, 0.01) << h.Ka;
    EXPECT_NEAR(r.damping(0, 0) / (V * w) / h.nu, 1.0, 0.03) << h.Ka;
  }
}

// Without the lid the coarse hemisphere's damping turns negative at its first irregular
// frequency (Ka 2.58 for this 128-panel mesh; measured nu = -0.093); with it, nu is within
// 5 % of Hulme's interpolated between Ka 2.5 and 3.0 (measured 0.0657).
TEST(PanelMethod, LidRemovesTheHemispheresIrregularFrequency) {
  const double V = 2.0 / 3.0 * pi, g = 9.81, Ka = 2.58, w = std::sqrt(g * Ka);
  const double nu_ref = hulme_heave[2].nu + (Ka - 2.5) / 0.5 * (hulme_heave[3].nu - hulme_heave[2].nu);
  const double nu_plain = panel_radiation(make_panel_mesh(half_hemisphere(8)), w, g, 1.0, 0.0).damping(0, 0) / (V * w);
  const double nu_lid =
      panel_radiation(make_panel_mesh(half_hemisphere(8), hemisphere_lid(4)), w, g, 1.0, 0.0).damping(0, 0) / (V * w);
  EXPECT_GT(std::abs(nu_plain / nu_ref - 1.0), 0.5);
  EXPECT_NEAR(nu_lid / nu_ref, 1.0, 0.05);
}

// The KCS's heave damping through its first irregular frequency (6.3 rad/s; the box estimate
// 6.23): with the lid the curve is smooth (its second difference over 0.1 rad/s is within
// 1 % of the value; measured 0.04 %), without it B33 drops by a third at 6.3 (measured
// 2174 against 3241 at 6.2 and 2783 at 6.4, 8 girth panels).
TEST(PanelMethod, LidKeepsTheKcsDampingSmoothThroughTheIrregularFrequency) {
  const double g = 9.81, rho = 999.1;
  for (bool lid : {true, false}) {
    const PanelMesh mesh = make_panel_mesh(kcs_model(), 8, lid);
    EXPECT_EQ(mesh.lid_points.empty(), !lid);
    double b[3];
    for (int i = 0; i < 3; ++i) b[i] = panel_radiation(mesh, 6.2 + 0.1 * i, g, rho, 0.0).damping(0, 0);
    const double curvature = std::abs(b[1] - 0.5 * (b[0] + b[2])) / b[1];
    if (lid) EXPECT_LT(curvature, 0.01);
    else EXPECT_GT(curvature, 0.10);
  }
}

TEST(PanelMethod, KcsLidPointsLieInsideTheWaterline) {
  const PanelMesh& m = kcs_mesh();
  ASSERT_GT(m.lid_points.size(), 100u);
  double y_max = 0;
  for (const auto& p : m.panels)
    for (const auto& v : p.vertices) y_max = std::max(y_max, v.y());
  for (const auto& q : m.lid_points) {
    EXPECT_EQ(q.z(), 0.0);
    EXPECT_GT(q.y(), 0.0);
    EXPECT_LT(q.y(), y_max);
  }
}

TEST(PanelMethod, KcsMeshIsClosedAndHoldsTheHullsVolume) {
  const PanelMesh& m = kcs_mesh();
  EXPECT_GT(m.panels.size(), 500u);
  EXPECT_NEAR(m.volume_m3 / kcs_model().volume_m3, 1.0, 0.015);
  double nx = 0, ny = 0;
  for (const auto& p : m.panels) {
    nx += p.area * p.normal.x();
    ny += p.area * p.normal.y();
  }
  EXPECT_LT(std::abs(nx), 1e-3 * m.wetted_area_m2);  // closed in x (the caps close the ends)
  EXPECT_GT(ny, 0.0);                               // the half hull faces +y
}

// A slender hull: the 3-D zero-speed heave added mass and damping close to strip theory's
// integrals of the sections' values at the same frequency (measured: +0.5 % and -4.0 % at
// lambda/L 1.15; `propwave radiation` gives both), pitch damping lower where the ends matter.
TEST(PanelMethod, KcsHeaveCoefficientsCloseToStripTheory) {
  const double g = 9.81, rho = 999.1, w = 4.3616;
  const auto r = panel_radiation(kcs_mesh(), w, g, rho, 0.0);
  double a = 0, b = 0;
  const auto& m = kcs_model();
  std::vector<double> as, bs;
  for (const auto& s : m.sections) {
    if (s.area_m2 <= 1e-9 || s.lobes.empty()) {
      as.push_back(0);
      bs.push_back(0);
      continue;
    }
    const auto h = frank_heave(s.lobes, w, g, rho, 16);
    as.push_back(h.added_mass);
    bs.push_back(h.damping);
  }
  for (std::size_t i = 1; i < m.x.size(); ++i) {
    a += 0.5 * (as[i] + as[i - 1]) * (m.x[i] - m.x[i - 1]);
    b += 0.5 * (bs[i] + bs[i - 1]) * (m.x[i] - m.x[i - 1]);
  }
  EXPECT_NEAR(r.added_mass(0, 0) / a, 1.0, 0.05);
  EXPECT_NEAR(r.damping(0, 0) / b, 1.0, 0.10);
  EXPECT_NEAR(r.added_mass(0, 1), r.added_mass(1, 0), 0.01 * std::abs(r.added_mass(0, 1)));  // symmetric
}

// Against the source's 3-D (AQWA) table, method.md section 3, at the tolerances reached
// (docs/validation.md section 4): pitch amplitude within 10 % at each wave length; heave
// within 20 % at lambda/L 1.0 and 1.15 but +31 % at 1.30; pitch lags within 0.40 rad
// (measured +0.34, +0.34, +0.27), heave lags within 0.65 rad (+0.59, +0.51, +0.30).
TEST(PanelMethodValidation, KcsAgainstTheSource3dValues) {
  struct Ref {
    double lol, heave, pitch, phi_h, phi_p;
  };
  const Ref table[] = {{1.00, 0.714, 0.613, 0.8800, 3.0818}, {1.15, 0.996, 0.844, 0.3397, 2.6240}, {1.30, 0.984, 0.922, 0.0906, 2.3532}};
  for (const Ref& ref : table) {
    const HeadSeaResponse r = head_sea_response_panel(kcs_model(), kcs_mesh(), PanelOptions{}, ref.lol, 2.196, fresh_water(15));
    EXPECT_NEAR(r.rao.pitch_amp / ref.pitch, 1.0, 0.10) << ref.lol;
    EXPECT_NEAR(r.rao.heave_amp / ref.heave, 1.0, ref.lol < 1.2 ? 0.20 : 0.35) << ref.lol;
    EXPECT_LT(std::abs(wrap_phase(r.rao.pitch_phase - ref.phi_p)), 0.40) << ref.lol;
    EXPECT_LT(std::abs(wrap_phase(r.rao.heave_phase - ref.phi_h)), 0.65) << ref.lol;
  }
}

TEST(PanelMethod, LongWavesFollowTheSurface) {
  const HeadSeaResponse r = head_sea_response_panel(kcs_model(), kcs_mesh(), PanelOptions{}, 8.0, 2.196, fresh_water(15));
  EXPECT_NEAR(r.rao.heave_amp, 1.0, 0.02);
  EXPECT_NEAR(r.rao.pitch_amp, 1.0, 0.10);
  EXPECT_NEAR(r.rao.heave_phase, 0.0, 0.05);
}

// Without the lid a wave near the irregular frequency is refused; with it, it is computed.
TEST(PanelMethod, RefusesWavesNearTheIrregularFrequencyOnlyWithoutTheLid) {
  const PanelMesh plain = make_panel_mesh(kcs_model(), 6, false);
  EXPECT_THROW(head_sea_response_panel(kcs_model(), plain, PanelOptions{}, 0.6, 2.196, fresh_water(15)), InputError);
  const PanelMesh lid = make_panel_mesh(kcs_model(), 6, true);
  const HeadSeaResponse r = head_sea_response_panel(kcs_model(), lid, PanelOptions{}, 0.6, 2.196, fresh_water(15));
  EXPECT_GT(r.rao.heave_amp, 0.0);
  EXPECT_LT(r.rao.heave_amp, 0.3);
}

// The report's grid starts at the shortest wave the method accepts.
TEST(PanelMethod, ReportGridStartsAtTheShortestAcceptedWave) {
  auto strip = std::make_shared<StripSetup>();
  strip->model = kcs_model();
  strip->speed_mps = 2.196;
  strip->water = fresh_water(15);
  auto setup = std::make_shared<PanelSetup>();
  setup->strip = strip;
  setup->mesh = make_panel_mesh(kcs_model(), 4, false);
  const PanelMotions panel(setup);
  const double shortest = panel.shortest_lambda_over_L();
  const auto grid = panel.report_grid();
  ASSERT_FALSE(grid.empty());
  EXPECT_GE(grid.front(), shortest);
  EXPECT_LT(grid.front(), shortest + 0.05 + 1e-9);
  EXPECT_NEAR(grid.back(), 2.0, 1e-9);
  EXPECT_NO_THROW(panel.at(shortest * 1.01));
  EXPECT_THROW(panel.at(shortest * 0.99), InputError);
  // With the lid every wave is accepted and the grid starts at 0.5.
  auto with_lid = std::make_shared<PanelSetup>(*setup);
  with_lid->mesh = make_panel_mesh(kcs_model(), 4, true);
  const PanelMotions lid(with_lid);
  EXPECT_EQ(lid.shortest_lambda_over_L(), 0.0);
  EXPECT_NEAR(lid.report_grid().front(), 0.5, 1e-12);
}

// An n-point Gauss-Legendre rule integrates polynomials of degree 2n - 1 exactly.
TEST(Quadrature, GaussLegendreIsExactToDegreeTwoNMinusOne) {
  for (int n : {1, 2, 5, 16}) {
    const QuadratureRule q = gauss_legendre(n);
    for (int d = 0; d <= 2 * n - 1; ++d) {
      double s = 0;
      for (std::size_t i = 0; i < q.nodes.size(); ++i) s += q.weights[i] * std::pow(q.nodes[i], d);
      EXPECT_NEAR(s, d % 2 ? 0.0 : 2.0 / (d + 1), 1e-13) << n << " " << d;
    }
  }
}
