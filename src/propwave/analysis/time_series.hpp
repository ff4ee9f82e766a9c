#pragma once
// Statistics of force histories (method.md step 6): means over whole encounter periods after
// the discarded start-up, and amplitudes at the encounter and blade rates by a least-squares
// fit of y(t) ~ mean + sum_k A_k sin(omega_k t - phi_k) over the same window.
#include <vector>

namespace propwave {

struct AnalysisWindow {
  double t_start_s = 0;
  double t_end_s = 0;
};

// Trapezoidal mean of y over [t_start, t_end] (samples inside the window; ends interpolated).
double window_mean(const std::vector<double>& t, const std::vector<double>& y,
                   const AnalysisWindow& w);

struct HarmonicComponent {
  double omega = 0;      // rad/s
  double amplitude = 0;  // A_k
  double phase_lag = 0;  // phi_k [rad], y ~ A sin(omega t - phi)
};

struct HarmonicFit {
  double mean = 0;  // the fitted constant (the trapezoidal mean is window_mean)
  std::vector<HarmonicComponent> components;
  double rms_residual = 0;
};

// Amplitudes at or under this fraction of the window's largest |y| are the fit's rounding, not a
// component: they are reported as 0 with phase 0. (A constant history fits 4e-17 of its value
// at any frequency, with an arbitrary phase; the quasi-steady model's heave-and-pitch thrust,
// which has no encounter-rate part by symmetry, fits 5e-12. The smallest physical amplitude
// the docs quote is 8e-8 of its mean.)
inline constexpr double harmonic_rounding_floor = 1e-9;

// Least-squares fit at the given angular frequencies over the window. Frequencies closer than
// half the window's resolution (pi / (t_end - t_start)) to an earlier one, or non-positive,
// are fitted once and reported with the earlier one's values. Throws NumericalError when the
// window holds fewer samples than unknowns.
HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& y,
                          const AnalysisWindow& w, const std::vector<double>& omegas);

}  // namespace propwave
