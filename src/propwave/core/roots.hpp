#pragma once
// The project's one scalar root finder: Brent's method (Brent 1973, "Algorithms for
// Minimization without Derivatives", ch. 4), on a bracket that must change sign.
#include <cmath>
#include <string>
#include <utility>

#include "propwave/core/error.hpp"

namespace propwave {

struct RootResult {
  double x;
  int iterations;
};

template <class F>
RootResult brent_root(F&& f, double a, double b, double xtol = 1e-12, int max_iter = 200) {
  double fa = f(a), fb = f(b);
  if (!std::isfinite(fa) || !std::isfinite(fb))
    throw NumericalError("brent_root: function is not finite at the bracket ends");
  if (fa == 0.0) return {a, 0};
  if (fb == 0.0) return {b, 0};
  if ((fa > 0) == (fb > 0))
    throw NumericalError("brent_root: the bracket [" + std::to_string(a) + ", " +
                         std::to_string(b) + "] does not change sign");
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 1; it <= max_iter; ++it) {
    if ((fb > 0) == (fc > 0)) {
      c = a; fc = fa; d = b - a; e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b; b = c; c = a; fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2.0 * 2.2e-16 * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return {b, it};
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d; d = p / q;
      } else {
        d = m; e = d;
      }
    } else {
      d = m; e = d;
    }
    a = b; fa = fb;
    b += (std::abs(d) > tol) ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    if (!std::isfinite(fb)) throw NumericalError("brent_root: function became non-finite");
  }
  throw NumericalError("brent_root: no convergence in " + std::to_string(max_iter) +
                       " iterations");
}

}  // namespace propwave
