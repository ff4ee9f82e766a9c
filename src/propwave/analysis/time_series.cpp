#include "propwave/analysis/time_series.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {

double window_mean(const std::vector<double>& t, const std::vector<double>& y,
                   const AnalysisWindow& w) {
  if (t.size() != y.size() || t.size() < 2 || !(w.t_end_s > w.t_start_s))
    throw NumericalError("window_mean: empty or inconsistent series");
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double a = std::max(t[i], w.t_start_s), b = std::min(t[i + 1], w.t_end_s);
    if (b <= a) continue;
    const double h = t[i + 1] - t[i];
    auto at = [&](double s) { return y[i] + (y[i + 1] - y[i]) * (s - t[i]) / h; };
    integral += 0.5 * (at(a) + at(b)) * (b - a);
  }
  const double span = std::min(w.t_end_s, t.back()) - std::max(w.t_start_s, t.front());
  if (!(span > 0)) throw NumericalError("window_mean: window outside the series");
  return integral / span;
}

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& y,
                          const AnalysisWindow& w, const std::vector<double>& omegas) {
  const double resolution = pi / (w.t_end_s - w.t_start_s);
  std::vector<double> distinct;  // frequencies actually fitted
  std::vector<int> map_to(omegas.size(), -1);
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    if (!(omegas[k] > 0.0)) continue;
    for (std::size_t j = 0; j < distinct.size(); ++j)
      if (std::abs(distinct[j] - omegas[k]) < 0.5 * resolution) map_to[k] = static_cast<int>(j);
    if (map_to[k] < 0) {
      map_to[k] = static_cast<int>(distinct.size());
      distinct.push_back(omegas[k]);
    }
  }
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= w.t_start_s - 1e-12 && t[i] <= w.t_end_s + 1e-12) idx.push_back(i);
  const Eigen::Index unknowns = 1 + 2 * static_cast<Eigen::Index>(distinct.size());
  if (static_cast<Eigen::Index>(idx.size()) < unknowns + 1)
    throw NumericalError("fit_harmonics: too few samples in the analysis window");
  Eigen::MatrixXd A(static_cast<Eigen::Index>(idx.size()), unknowns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(idx.size()));
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    const double tt = t[idx[static_cast<std::size_t>(r)]];
    A(r, 0) = 1.0;
    for (std::size_t j = 0; j < distinct.size(); ++j) {
      const auto c = static_cast<Eigen::Index>(1 + 2 * j);
      A(r, c) = std::sin(distinct[j] * tt);
      A(r, c + 1) = std::cos(distinct[j] * tt);
    }
    b(r) = y[idx[static_cast<std::size_t>(r)]];
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  // Below this the amplitude is the fit's rounding of a component that is not there, and its
  // phase is meaningless (time_series.hpp).
  const double floor = harmonic_rounding_floor * b.cwiseAbs().maxCoeff();
  HarmonicFit fit;
  fit.mean = x(0);
  fit.rms_residual = std::sqrt((A * x - b).squaredNorm() / static_cast<double>(b.size()));
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    HarmonicComponent c;
    c.omega = omegas[k];
    if (map_to[k] >= 0) {
      const auto col = static_cast<Eigen::Index>(1 + 2 * map_to[k]);
      const double bs = x(col), ac = x(col + 1);  // y ~ bs sin + ac cos = A sin(wt - phi)
      c.amplitude = std::hypot(bs, ac);
      c.phase_lag = std::atan2(-ac, bs);
      if (c.amplitude <= floor) c = HarmonicComponent{omegas[k], 0.0, 0.0};
    }
    fit.components.push_back(c);
  }
  if (!std::isfinite(fit.mean) || !std::isfinite(fit.rms_residual))
    throw NumericalError("fit_harmonics: the fit is not finite");
  return fit;
}

}  // namespace propwave
