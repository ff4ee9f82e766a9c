#pragma once
// Grid / time-step verification by the Stern et al. (2001) procedure, as adopted by ITTC
// 7.5-03-01-01 (method.md step 8). Solutions are ordered coarse S1, medium S2, fine S3 with a
// constant refinement ratio r:
//   eps21 = S2 - S1, eps32 = S3 - S2, R = eps32 / eps21,
//   P = ln(eps21 / eps32) / ln r, C = (r^P - 1) / (r^P_est - 1),
//   delta_RE = -eps32 / (r^P - 1) (Richardson estimate of the fine solution's error S3 - S_exact),
//   U = [9.6 (1 - C)^2 + 1.1] |delta_RE|   if |1 - C| <  0.125,
//   U = [2 |1 - C| + 1] |delta_RE|         if |1 - C| >= 0.125   (Stern et al. 2001, eq. 27-28),
//   corrected: U_c = [2.4 (1 - C)^2 + 0.1] |delta_RE| or |1 - C| |delta_RE|, S_c = S3 - delta_RE.
// Oscillatory convergence (R < 0): U = (max - min) / 2 of the three solutions.
// Divergence (R >= 1): no uncertainty can be estimated.
#include <string>

namespace propwave {

enum class Convergence { monotonic, oscillatory, divergent, exact };
std::string to_string(Convergence c);

struct VerificationResult {
  double eps21 = 0, eps32 = 0, R = 0;
  Convergence convergence = Convergence::divergent;
  double P = 0, C = 0;           // only for monotonic convergence
  double delta_RE = 0;           // Richardson error estimate of S3: S3 - S_exact
  double uncertainty = 0;        // U, same units as S (NaN when divergent)
  double uncertainty_corrected = 0;
  double corrected_value = 0;    // S3 - delta_RE, the Richardson-extrapolated value
  double uncertainty_percent = 0;  // 100 U / |S3|
};

VerificationResult stern_verification(double S1_coarse, double S2, double S3_fine, double r,
                                      double P_est);

}  // namespace propwave
