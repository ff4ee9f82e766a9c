#include "propwave/core/expint.hpp"

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {

namespace {
constexpr double euler_gamma = 0.57721566490153286061;

std::complex<double> series(std::complex<double> z) {
  // E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!)
  std::complex<double> term = 1.0, sum = 0.0;
  for (int n = 1; n < 400; ++n) {
    term *= -z / static_cast<double>(n);
    const std::complex<double> add = term / static_cast<double>(n);
    sum += add;
    if (std::abs(add) < 1e-17 * std::abs(sum)) break;
  }
  return -euler_gamma - std::log(z) - sum;
}

std::complex<double> continued_fraction(std::complex<double> z) {
  // E1(z) = e^{-z} / (z + 1 - 1^2/(z + 3 - 2^2/(z + 5 - ...))), modified Lentz.
  const double tiny = 1e-300;
  std::complex<double> b = z + 1.0, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 5000; ++i) {
    const double a = -static_cast<double>(i) * static_cast<double>(i);
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const std::complex<double> del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) return h * std::exp(-z);
  }
  throw NumericalError("expint_e1: continued fraction did not converge");
}
}  // namespace

std::complex<double> expint_e1(std::complex<double> z) {
  const double r = std::abs(z);
  if (r == 0.0) throw NumericalError("expint_e1: E1(0) is infinite");
  // The series is accurate where |E1| is not much smaller than e^{|z|} eps: near the origin
  // and close to the negative real axis. Elsewhere the continued fraction converges quickly.
  const bool near_cut = z.real() < 0.0 && std::abs(z.imag()) < 6.0;
  if (r <= 3.0 || near_cut) {
    std::complex<double> zz = z;
    if (zz.imag() == 0.0 && zz.real() < 0.0) zz = {zz.real(), +0.0};
    return series(zz);
  }
  return continued_fraction(z);
}

}  // namespace propwave
