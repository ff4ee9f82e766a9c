#include "propwave/core/interp.hpp"

#include <algorithm>
#include <cmath>

#include "propwave/core/error.hpp"

namespace propwave {

Interpolant1D::Interpolant1D(std::vector<double> x, std::vector<double> y, InterpMethod method)
    : x_(std::move(x)), y_(std::move(y)), method_(method) {
  if (x_.size() != y_.size() || x_.size() < 2)
    throw Error("Interpolant1D: need at least two (x, y) pairs of equal count");
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) throw Error("Interpolant1D: abscissae must be strictly increasing");
  const std::size_t n = x_.size();
  slope_.assign(n, 0.0);
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    d[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (method_ == InterpMethod::linear || n == 2) {
    for (std::size_t i = 0; i < n; ++i) slope_[i] = d[std::min(i, n - 2)];
    return;
  }
  // Fritsch-Carlson: weighted harmonic mean of neighbouring secants, zero at extrema.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0.0) {
      slope_[i] = 0.0;
    } else {
      const double w1 = 2.0 * h[i] + h[i - 1];
      const double w2 = h[i] + 2.0 * h[i - 1];
      slope_[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
    }
  }
  // End slopes: three-point formula, limited to keep monotonicity (Moler, NCM pchip).
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0.0) s = 0.0;
    else if (d0 * d1 <= 0.0 && std::abs(s) > std::abs(3.0 * d0)) s = 3.0 * d0;
    return s;
  };
  slope_[0] = end_slope(h[0], h[1], d[0], d[1]);
  slope_[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
}

std::size_t Interpolant1D::segment(double x) const {
  auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = (it == x_.begin()) ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  return std::min(i, x_.size() - 2);
}

double Interpolant1D::operator()(double x) const {
  if (x <= x_.front()) return y_.front() + slope_.front() * (x - x_.front());
  if (x >= x_.back()) return y_.back() + slope_.back() * (x - x_.back());
  const std::size_t i = segment(x);
  const double h = x_[i + 1] - x_[i];
  const double s = (x - x_[i]) / h;
  if (method_ == InterpMethod::linear) return y_[i] + s * (y_[i + 1] - y_[i]);
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y_[i] + h10 * h * slope_[i] + h01 * y_[i + 1] + h11 * h * slope_[i + 1];
}

double Interpolant1D::derivative(double x) const {
  if (x <= x_.front()) return slope_.front();
  if (x >= x_.back()) return slope_.back();
  const std::size_t i = segment(x);
  const double h = x_[i + 1] - x_[i];
  if (method_ == InterpMethod::linear) return (y_[i + 1] - y_[i]) / h;
  const double s = (x - x_[i]) / h;
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1;
  const double d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
  return (d00 * y_[i] + d01 * y_[i + 1]) / h + d10 * slope_[i] + d11 * slope_[i + 1];
}

}  // namespace propwave
