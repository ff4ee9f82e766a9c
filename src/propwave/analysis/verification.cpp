#include "propwave/analysis/verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "propwave/core/error.hpp"

namespace propwave {

std::string to_string(Convergence c) {
  switch (c) {
    case Convergence::monotonic: return "monotonic";
    case Convergence::oscillatory: return "oscillatory";
    case Convergence::divergent: return "divergent";
    case Convergence::exact: return "exact";
  }
  return "?";
}

VerificationResult stern_verification(double S1, double S2, double S3, double r, double P_est) {
  if (!(r > 1.0) || !std::isfinite(r)) throw InputError("verification", "refinement ratio r", std::to_string(r), "a finite r > 1");
  if (!std::isfinite(S1) || !std::isfinite(S2) || !std::isfinite(S3))
    throw InputError("verification", "solutions S1 S2 S3",
                     std::to_string(S1) + " " + std::to_string(S2) + " " + std::to_string(S3), "three finite numbers");
  if (!(P_est > 0.0) || !std::isfinite(P_est))
    throw InputError("verification", "P_est", std::to_string(P_est), "a positive order");
  VerificationResult v;
  v.eps21 = S2 - S1;
  v.eps32 = S3 - S2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  v.P = v.C = v.delta_RE = nan;
  v.corrected_value = S3;
  if (v.eps21 == 0.0 && v.eps32 == 0.0) {
    v.convergence = Convergence::exact;
    v.R = 0.0;
    v.uncertainty = v.uncertainty_corrected = v.uncertainty_percent = 0.0;
    return v;
  }
  v.R = v.eps21 != 0.0 ? v.eps32 / v.eps21 : std::numeric_limits<double>::infinity();
  if (v.R > 0.0 && v.R < 1.0) {
    v.convergence = Convergence::monotonic;
    v.P = std::log(v.eps21 / v.eps32) / std::log(r);
    const double rp = std::pow(r, v.P);
    v.C = (rp - 1.0) / (std::pow(r, P_est) - 1.0);
    // Richardson: S_exact ~ S3 + eps32 / (r^P - 1); the error of S3 is S3 - S_exact (Stern et
    // al. 2001 eq. 10, delta*_RE = eps21 / (r^P - 1) with their 1 = fine, 2 = medium).
    v.delta_RE = -v.eps32 / (rp - 1.0);
    const double d = std::abs(v.delta_RE), oneC = std::abs(1.0 - v.C);
    v.uncertainty = oneC < 0.125 ? (9.6 * (1 - v.C) * (1 - v.C) + 1.1) * d : (2.0 * oneC + 1.0) * d;
    v.uncertainty_corrected = oneC < 0.125 ? (2.4 * (1 - v.C) * (1 - v.C) + 0.1) * d : oneC * d;
    v.corrected_value = S3 - v.delta_RE;
  } else if (v.R == 0.0) {
    v.convergence = Convergence::exact;  // the fine pair agrees exactly
    v.uncertainty = v.uncertainty_corrected = 0.0;
  } else if (v.R < 0.0) {
    v.convergence = Convergence::oscillatory;
    v.uncertainty = 0.5 * (std::max({S1, S2, S3}) - std::min({S1, S2, S3}));
    v.uncertainty_corrected = nan;
  } else {
    v.convergence = Convergence::divergent;
    v.uncertainty = v.uncertainty_corrected = nan;
  }
  v.uncertainty_percent = S3 != 0.0 ? 100.0 * v.uncertainty / std::abs(S3) : nan;
  return v;
}

}  // namespace propwave
