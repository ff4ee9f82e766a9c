// Transfer-function tables, phase conventions and resistance in waves.
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/resistance/resistance.hpp"
#include "propwave/seakeeping/motion_rao.hpp"
#include "propwave/waves/regular_wave.hpp"

using namespace propwave;

TEST(MotionRaoTable, ReturnsTableRowsExactlyAndInterpolatesBetween) {
  const MotionRaoTable t({{1.0, 0.714, 0.88, 0.613, 3.0818}, {1.15, 0.996, 0.3397, 0.844, 2.624}},
                         "test");
  const MotionRao a = t.at(1.15);
  EXPECT_DOUBLE_EQ(a.heave_amp, 0.996);
  EXPECT_DOUBLE_EQ(a.pitch_phase, 2.624);
  const MotionRao m = t.at(1.075);
  EXPECT_NEAR(m.heave_amp, 0.5 * (0.714 + 0.996), 1e-12);
  EXPECT_NEAR(m.heave_phase, 0.5 * (0.88 + 0.3397), 1e-12);
}

TEST(MotionRaoTable, InterpolatesPhaseAcrossTheBranchCut) {
  // 3.0 and -3.0 rad are 0.28 rad apart across pi; halfway is pi, not 0.
  const MotionRaoTable t({{1.0, 1, 3.0, 1, 0}, {2.0, 1, -3.0, 1, 0}}, "test");
  EXPECT_NEAR(std::abs(wrap_phase(t.at(1.5).heave_phase)), pi, 1e-12);
}

TEST(MotionRaoTable, LambdaOutsideTableIsAnInputError) {
  const MotionRaoTable t({{1.0, 0.7, 0.9, 0.6, 3.0}, {1.3, 1.0, 0.1, 0.9, 2.3}}, "motions.csv");
  try {
    (void)t.at(1.5);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("motions.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("1.5"), std::string::npos);
  }
}

TEST(PhaseConvention, ComplexAmplitudeRoundTripsAndMeansLag) {
  // x(t) = Im{X e^{i w t}}, X = A e^{-i phi}  <=>  x = A sin(w t - phi).
  const double A = 0.8, phi = 2.3, w = 1.7, t = 0.9;
  const auto X = to_complex(A, phi);
  EXPECT_NEAR(std::imag(X * std::polar(1.0, w * t)), A * std::sin(w * t - phi), 1e-14);
  const auto [a2, p2] = from_complex(X);
  EXPECT_NEAR(a2, A, 1e-14);
  EXPECT_NEAR(p2, phi, 1e-14);
}

TEST(AddedResistance, StandardDefinitionByHand) {
  // sigma 9.88, rho 999.1, g 9.80665, zeta_a 0.06975, B 1.019, L 7.2785
  const double Rw = added_resistance_N(9.88, 999.1, 9.80665, 0.06975, 1.019, 7.2785);
  const double hand = 9.88 * 999.1 * 9.80665 * 0.06975 * 0.06975 * 1.019 * 1.019 / 7.2785;
  EXPECT_NEAR(Rw, hand, 1e-12);
  EXPECT_NEAR(Rw, 67.2, 0.1);  // the 1.15 / 1/60 case of the reference study
}

TEST(AddedResistance, ScalesWithWaveAmplitudeSquared) {
  const Water w = fresh_water(15.0);
  const RegularWave a = head_wave(8.0, 8.0 / 60, 2.0, w.gravity_mps2);
  const RegularWave b = head_wave(8.0, 8.0 / 30, 2.0, w.gravity_mps2);
  const auto ra = resistance_in_waves(84.0, 9.0, w, a, 1.0, 7.0);
  const auto rb = resistance_in_waves(84.0, 9.0, w, b, 1.0, 7.0);
  EXPECT_NEAR(rb.added_N / ra.added_N, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(ra.total_N, ra.calm_N + ra.added_N);
}

TEST(SigmaAwTable, InterpolatesAndRefusesToExtrapolate) {
  const SigmaAwTable t({1.0, 1.15, 1.3}, {7.94, 9.88, 7.56}, "sigma.csv");
  EXPECT_DOUBLE_EQ(t.sigma_aw(1.15), 9.88);
  EXPECT_NEAR(t.sigma_aw(1.225), 0.5 * (9.88 + 7.56), 1e-12);
  EXPECT_THROW((void)t.sigma_aw(0.9), InputError);
}
