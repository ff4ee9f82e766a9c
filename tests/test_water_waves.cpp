// Water properties and regular head waves.
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/waves/regular_wave.hpp"

using namespace propwave;

// Reference values: ITTC Recommended Procedure 7.5-02-01-03 (2011), fresh water and seawater
// properties tables. Tolerance 0.02 % on density and 0.5 % on viscosity: the table rounds
// and the formulas differ slightly from the IAPWS-based ones behind the table.
TEST(Water, FreshWaterAt15CMatchesIttcTable) {
  const Water w = fresh_water(15.0);
  EXPECT_NEAR(w.density_kgpm3, 999.10, 999.10 * 2e-4);
  EXPECT_NEAR(w.kinematic_viscosity_m2ps, 1.1386e-6, 1.1386e-6 * 5e-3);
}

TEST(Water, SeaWaterAt15CMatchesIttcTable) {
  const Water w = sea_water(15.0, 35.0);  // practical salinity 35 = absolute 35.165 g/kg
  EXPECT_NEAR(w.density_kgpm3, 1026.02, 1026.02 * 4e-4);
  EXPECT_NEAR(w.kinematic_viscosity_m2ps, 1.1892e-6, 1.1892e-6 * 5e-3);
}

TEST(Water, TemperatureOutsideRangeIsAnInputError) {
  EXPECT_THROW(fresh_water(-5.0), InputError);
  EXPECT_THROW(sea_water(60.0), InputError);
}

TEST(RegularWave, HeadSeaEncounterFrequency) {
  const double L = 7.2785, Vs = 2.196, g = standard_gravity;
  const RegularWave w = head_wave(1.15 * L, 1.15 * L / 60.0, Vs, g);
  const double k = two_pi / (1.15 * L);
  EXPECT_NEAR(w.wave_number, k, 1e-12);
  EXPECT_NEAR(w.omega0, std::sqrt(g * k), 1e-12);
  EXPECT_NEAR(w.omega_e, std::sqrt(g * k) + k * Vs, 1e-12);
  EXPECT_NEAR(w.amplitude_m, 1.15 * L / 120.0, 1e-12);
  EXPECT_NEAR(w.encounter_period_s, two_pi / w.omega_e, 1e-12);
}

TEST(RegularWave, ElevationAtCgIsSineOfEncounterPhase) {
  const RegularWave w = head_wave(8.0, 0.1, 2.0, standard_gravity);
  EXPECT_NEAR(wave_elevation(w, 0.0, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(wave_elevation(w, 0.0, 0.25 * w.encounter_period_s), w.amplitude_m, 1e-12);
}

TEST(RegularWave, OrbitalVelocitySatisfiesKinematicSurfaceCondition) {
  // Linear kinematic condition in the earth frame, w = d(zeta)/dt at a fixed earth point;
  // in the ship frame (moving at Vs, +x) that is d/dt|ship - Vs d/dx.
  const double Vs = 2.196;
  const RegularWave w = head_wave(8.37, 0.14, Vs, standard_gravity);
  const double h = 1e-6;
  for (double t : {0.1, 0.37, 0.9}) {
    for (double x : {-3.4, 0.0, 1.7}) {
      const double dzdt = (wave_elevation(w, x, t + h) - wave_elevation(w, x, t - h)) / (2 * h);
      const double dzdx = (wave_elevation(w, x + h, t) - wave_elevation(w, x - h, t)) / (2 * h);
      EXPECT_NEAR(orbital_velocity(w, x, 0.0, t).z(), dzdt - Vs * dzdx, 1e-6);
    }
  }
}

TEST(RegularWave, OrbitalVelocityIsDivergenceFreeAndDecaysWithDepth) {
  const RegularWave w = head_wave(8.37, 0.14, 2.196, standard_gravity);
  const double h = 1e-6, x = 0.3, z = -0.2, t = 0.4;
  const double dudx = (orbital_velocity(w, x + h, z, t).x() - orbital_velocity(w, x - h, z, t).x()) / (2 * h);
  const double dwdz = (orbital_velocity(w, x, z + h, t).z() - orbital_velocity(w, x, z - h, t).z()) / (2 * h);
  EXPECT_NEAR(dudx + dwdz, 0.0, 1e-6);
  EXPECT_NEAR(orbital_velocity(w, x, z, t).norm(),
              w.amplitude_m * w.omega0 * std::exp(w.wave_number * z), 1e-12);
}

TEST(RegularWave, RejectsNonPositiveLength) {
  EXPECT_THROW(head_wave(0.0, 0.1, 1.0, standard_gravity), InputError);
  EXPECT_THROW(head_wave(5.0, -0.1, 1.0, standard_gravity), InputError);
}
