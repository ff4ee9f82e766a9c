// Time-series statistics and the Stern et al. verification procedure.
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/analysis/time_series.hpp"
#include "propwave/analysis/verification.hpp"
#include "propwave/core/constants.hpp"

using namespace propwave;

TEST(HarmonicFit, RecoversMeanAmplitudesAndLagsOfTwoRates) {
  const double we = 4.36, wb = two_pi * 5 * 13.38;
  std::vector<double> t, y;
  for (int i = 0; i <= 20000; ++i) {
    const double tt = i * 1e-4 * 4 * two_pi / we / 2;
    t.push_back(tt);
    y.push_back(0.257 + 0.003 * std::sin(we * tt - 0.7) + 0.001 * std::sin(wb * tt - 2.0));
  }
  const AnalysisWindow w{two_pi / we, 4 * two_pi / we};
  const HarmonicFit f = fit_harmonics(t, y, w, {we, 2 * we, wb});
  EXPECT_NEAR(f.mean, 0.257, 1e-9);
  EXPECT_NEAR(f.components[0].amplitude, 0.003, 1e-9);
  EXPECT_NEAR(f.components[0].phase_lag, 0.7, 1e-6);
  EXPECT_NEAR(f.components[1].amplitude, 0.0, 1e-9);
  EXPECT_NEAR(f.components[2].amplitude, 0.001, 1e-9);
  EXPECT_NEAR(f.components[2].phase_lag, 2.0, 1e-5);
  EXPECT_NEAR(window_mean(t, y, w), 0.257, 2e-5);  // blade-rate residue over non-whole periods
}

// A constant history has no component at any rate: amplitude and phase exactly 0, not the
// fit's rounding (about 4e-17 of the value with an arbitrary phase, which the summaries used
// to print); a component of 1e-9, 4.5 times the floor here, is kept.
TEST(HarmonicFit, AConstantHistoryHasNoComponents) {
  const double we = 4.8, wb = two_pi * 5 * 11.8;
  std::vector<double> t, y, z;
  for (int i = 0; i <= 5000; ++i) {
    t.push_back(i * 4 * two_pi / we / 5000);
    y.push_back(0.2239004516);
    z.push_back(0.2239004516 + 1e-9 * std::sin(we * t.back() - 0.3));
  }
  const AnalysisWindow w{two_pi / we, 4 * two_pi / we};
  const HarmonicFit f = fit_harmonics(t, y, w, {we, 2 * we, wb});
  for (const auto& c : f.components) {
    EXPECT_EQ(c.amplitude, 0.0);
    EXPECT_EQ(c.phase_lag, 0.0);
  }
  const HarmonicFit g = fit_harmonics(t, z, w, {we});
  EXPECT_NEAR(g.components[0].amplitude, 1e-9, 1e-12);
  EXPECT_NEAR(g.components[0].phase_lag, 0.3, 1e-3);
}

TEST(WindowMean, IsExactForWholePeriods) {
  std::vector<double> t, y;
  for (int i = 0; i <= 4000; ++i) {
    t.push_back(i * 0.001);
    y.push_back(2.0 + std::sin(two_pi * t.back()));
  }
  EXPECT_NEAR(window_mean(t, y, {1.0, 3.0}), 2.0, 1e-6);
}

// Hand-worked example: S1 = 0.2000, S2 = 0.2100, S3 = 0.2140 with r = 2, P_est = 2.
//   eps21 = 0.0100, eps32 = 0.0040, R = 0.4 (monotonic), P = ln(2.5)/ln 2 = 1.321928,
//   r^P = 2.5, C = 1.5 / 3 = 0.5, delta_RE = -0.004 / 1.5 = -0.0026667 (S3 lies below the limit),
//   |1 - C| = 0.5 >= 0.125  ->  U = (2 * 0.5 + 1) * 0.0026667 = 0.0053333,
//   U_c = 0.5 * 0.0026667 = 0.0013333, S_c = 0.214 + 0.0026667 = 0.2166667: the limit of the
//   geometric sequence 0.2 + 0.01 / (1 - 0.4), as it must be.
TEST(SternVerification, HandWorkedMonotonicExample) {
  const VerificationResult v = stern_verification(0.2000, 0.2100, 0.2140, 2.0, 2.0);
  EXPECT_EQ(v.convergence, Convergence::monotonic);
  EXPECT_NEAR(v.R, 0.4, 1e-12);
  EXPECT_NEAR(v.P, std::log(2.5) / std::log(2.0), 1e-12);
  EXPECT_NEAR(v.C, 0.5, 1e-12);
  EXPECT_NEAR(v.delta_RE, -0.004 / 1.5, 1e-12);
  EXPECT_NEAR(v.uncertainty, 2.0 * 0.004 / 1.5, 1e-12);
  EXPECT_NEAR(v.uncertainty_corrected, 0.5 * 0.004 / 1.5, 1e-12);
  EXPECT_NEAR(v.corrected_value, 0.2 + 0.01 / (1.0 - 0.4), 1e-12);
}

TEST(SternVerification, NearTheoreticalOrderUsesTheQuadraticFactor) {
  // r = 2, eps32 = eps21 / 4 -> P = 2 = P_est, C = 1: U = 1.1 |delta_RE|.
  const VerificationResult v = stern_verification(1.0, 1.4, 1.5, 2.0, 2.0);
  EXPECT_NEAR(v.C, 1.0, 1e-12);
  EXPECT_NEAR(v.uncertainty, 1.1 * 0.1 / 3.0, 1e-12);
}

TEST(SternVerification, ClassifiesOscillationAndDivergence) {
  const auto osc = stern_verification(1.0, 1.2, 1.1, 1.31, 2.0);
  EXPECT_EQ(osc.convergence, Convergence::oscillatory);
  EXPECT_NEAR(osc.uncertainty, 0.1, 1e-12);
  const auto div = stern_verification(1.0, 1.1, 1.3, 1.31, 2.0);
  EXPECT_EQ(div.convergence, Convergence::divergent);
  EXPECT_TRUE(std::isnan(div.uncertainty));
}
