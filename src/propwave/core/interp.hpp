#pragma once
// The project's one 1-D interpolation routine: linear or monotone piecewise-cubic Hermite
// (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17(2)) on strictly increasing abscissae.
// Outside the data it extrapolates linearly from the end slopes; callers that must not
// extrapolate check contains() first.
#include <vector>

namespace propwave {

enum class InterpMethod { linear, pchip };

class Interpolant1D {
 public:
  Interpolant1D() = default;
  // Throws propwave::Error if x is not strictly increasing or sizes differ or < 2 points.
  Interpolant1D(std::vector<double> x, std::vector<double> y,
                InterpMethod method = InterpMethod::pchip);

  double operator()(double x) const;
  double derivative(double x) const;
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }
  bool contains(double x, double tol = 1e-12) const {
    return x >= x_.front() - tol && x <= x_.back() + tol;
  }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::size_t segment(double x) const;
  std::vector<double> x_, y_, slope_;  // slope_: node derivatives for pchip
  InterpMethod method_ = InterpMethod::linear;
};

}  // namespace propwave
