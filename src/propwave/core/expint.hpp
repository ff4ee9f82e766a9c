#pragma once
// The exponential integral E1(z) = int_z^inf e^{-t}/t dt for complex z, principal branch
// (cut along the negative real axis; on the cut the value from above, Im z = +0, is returned).
// Power series near the origin and close to the negative real axis, Lentz's continued
// fraction elsewhere (Abramowitz & Stegun 5.1.11 and 5.1.22; Press et al., Numerical Recipes,
// sec. 6.3). Relative accuracy about 1e-13 except very near zeros of Re or Im parts.
#include <complex>

namespace propwave {

std::complex<double> expint_e1(std::complex<double> z);

}  // namespace propwave
