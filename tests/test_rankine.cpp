// The forward-speed Rankine panel method (rankine.hpp): its free surface and beach against the
// free-surface Green function at zero speed, convergence with the free-surface panel length at
// the reference case's speed, and the radiation condition's limit.
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/io/hull_io.hpp"
#include "propwave/seakeeping/panel_motions.hpp"
#include "propwave/seakeeping/rankine.hpp"
#include "propwave/seakeeping/strip_theory.hpp"
#include "test_support.hpp"

using namespace propwave;
using namespace propwave::test;

namespace {
const StripModel& kcs_model() {
  static const StripModel m =
      make_strip_model(scaled(io::read_nmri_fix(shared_dir() / "data/kcs/kcs.fix", 230.0), 1.0 / 31.6), kcs_model_ship());
  return m;
}
const PanelMesh& kcs_hull() {
  static const PanelMesh m = make_panel_mesh(kcs_model(), 12, false);
  return m;
}
constexpr double omega_115 = 4.3616;  // the encounter frequency at lambda/L 1.15, Fr 0.26
}  // namespace

TEST(FreeSurfaceGrid, CoversTheDomainOutsideTheWaterline) {
  RankineOptions o;
  const FreeSurfaceGrid g = make_free_surface_grid(kcs_model(), o, false);
  ASSERT_EQ(g.panels.size(), static_cast<std::size_t>(g.columns * g.rows));
  const double L = kcs_model().lpp_m;
  double area = 0;
  for (const auto& p : g.panels) {
    EXPECT_LT(p.normal.z(), -0.999);  // into the fluid
    area += p.area;
  }
  // The rectangle less the half waterplane (trapezoidal between the stations).
  double awp = 0;
  const auto& m = kcs_model();
  for (std::size_t i = 0; i + 1 < m.sections.size(); ++i)
    awp += 0.5 * (m.sections[i].half_beam_wl_m + m.sections[i + 1].half_beam_wl_m) * (m.x[i + 1] - m.x[i]);
  const double rect = (g.x_bounds.back() - g.x_bounds.front()) * o.side_L * L;
  EXPECT_NEAR(area, rect - awp, 0.01 * awp);
  // No beach ahead of the bow at forward speed; the full beach at the side edge.
  EXPECT_EQ(g.beach[static_cast<std::size_t>((g.columns - 1) * g.rows)], 0.0);
  EXPECT_GT(g.beach[static_cast<std::size_t>(g.rows - 1)], 0.7);
}

// At zero speed with the beach all round the domain, the Rankine free surface must give what
// the free-surface Green function gives on the same hull panels (panel_motions.hpp, itself
// checked against Hulme's hemisphere). Measured: A33 +1.4 %, B33 +7.2 %, A55 +2.2 %, B55 +0.8 %,
// A35 +3.4 %, B35 +5.0 % (the beach's reflection is the difference: a stronger beach moves
// them more, docs/validation.md).
TEST(RankinePanel, AtZeroSpeedAgreesWithTheGreenFunction) {
  const Water water = fresh_water(15.0);
  RankineOptions o;
  o.upstream_L = 1.0;
  const RadiationCoefficients gf = panel_radiation(kcs_hull(), omega_115, water.gravity_mps2, water.density_kgpm3, kcs_model().zg_m);
  const FreeSurfaceGrid fs = make_free_surface_grid(kcs_model(), o, true);
  const RankineResult r = rankine_solve(kcs_model(), kcs_hull(), fs, o, omega_115, 0.0, 0.0, water);
  auto rel = [](double a, double b) { return std::abs(a / b - 1.0); };
  EXPECT_LT(rel(r.coefficients.added_mass(0, 0), gf.added_mass(0, 0)), 0.03);
  EXPECT_LT(rel(r.coefficients.damping(0, 0), gf.damping(0, 0)), 0.10);
  EXPECT_LT(rel(r.coefficients.added_mass(1, 1), gf.added_mass(1, 1)), 0.03);
  EXPECT_LT(rel(r.coefficients.damping(1, 1), gf.damping(1, 1)), 0.03);
  EXPECT_LT(rel(r.coefficients.added_mass(0, 1), gf.added_mass(0, 1)), 0.05);
  EXPECT_LT(rel(r.coefficients.damping(0, 1), gf.damping(0, 1)), 0.07);
  // Zero speed: the coefficients are symmetric.
  EXPECT_NEAR(r.coefficients.added_mass(0, 1), r.coefficients.added_mass(1, 0), 0.02 * std::abs(r.coefficients.added_mass(0, 1)));
}

// At Fr 0.26 and lambda/L 1.15 (tau = 0.98) the coefficients and the excitation must not move
// with the free-surface panel length: 0.025 against 0.0167 Lpp. Measured within 0.4 % (the
// cross-coupling B53, near zero, aside), where the three-point upwind scheme moved B55 by 10 %.
TEST(RankinePanel, ForwardSpeedConvergesWithThePanelLength) {
  const Water water = fresh_water(15.0);
  const double U = 2.196, k = two_pi / (1.15 * kcs_model().lpp_m);
  RankineResult r[2];
  for (int i = 0; i < 2; ++i) {
    RankineOptions o;
    o.dx_L = i == 0 ? 0.025 : 0.0167;
    r[i] = rankine_solve(kcs_model(), kcs_hull(), make_free_surface_grid(kcs_model(), o, false), o, omega_115, U, k, water);
  }
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      EXPECT_NEAR(r[1].coefficients.added_mass(a, b), r[0].coefficients.added_mass(a, b),
                  0.02 * std::abs(r[0].coefficients.added_mass(a, b)));
      if (!(a == 1 && b == 0)) {
        EXPECT_NEAR(r[1].coefficients.damping(a, b), r[0].coefficients.damping(a, b), 0.02 * std::abs(r[0].coefficients.damping(a, b)));
      }
    }
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(std::abs(r[1].excitation(j)), std::abs(r[0].excitation(j)), 0.02 * std::abs(r[0].excitation(j)));
  // Forward speed breaks the zero-speed symmetry of the cross-coupling.
  EXPECT_GT(std::abs(r[0].coefficients.damping(0, 1) - r[0].coefficients.damping(1, 0)), 0.5 * r[0].coefficients.damping(0, 0));
}

TEST(RankinePanel, RefusesAnEncounterFrequencyBelowTheRadiationConditionsLimit) {
  const Water water = fresh_water(15.0);
  RankineOptions o;
  const FreeSurfaceGrid fs = make_free_surface_grid(kcs_model(), o, false);
  try {
    rankine_solve(kcs_model(), kcs_hull(), fs, o, 1.0, 1.0, 0.0, water);  // tau = 0.10
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.25"), std::string::npos) << e.what();
  }
}
