#include "propwave/resistance/liu_papanikolaou.hpp"

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {

LiuPapanikolaouAddedResistance::LiuPapanikolaouAddedResistance(LiuPapanikolaouShip s) : ship_(s) {
  if (!(s.lpp_m > 0 && s.beam_m > 0 && s.draft_m > 0 && s.block_coefficient > 0 &&
        s.block_coefficient < 1 && s.entrance_length_m > 0 && s.kyy_over_L > 0))
    throw InputError("liu_papanikolaou", "ship particulars", "", "positive L, B, T, L_E, kyy and 0 < C_B < 1");
}

LiuPapanikolaouTerms liu_papanikolaou_head_waves(const LiuPapanikolaouShip& s, double lol) {
  if (!(lol > 0)) throw InputError("liu_papanikolaou", "lambda/L", std::to_string(lol), "a positive value");
  const double L = s.lpp_m, B = s.beam_m, T = s.draft_m, CB = s.block_coefficient, g = s.gravity_mps2;
  const double Fr = s.speed_mps / std::sqrt(g * L), kyy = s.kyy_over_L;
  const double lambda = lol * L, omega = std::sqrt(g * two_pi / lambda);
  const double trim_angle = std::atan(std::abs(s.trim_m) / L);
  const double lnBT = std::log(B / T);
  LiuPapanikolaouTerms t;
  const double a1 = 60.3 * std::pow(CB, 1.34) * std::pow(4.0 * kyy, 2) * std::pow(0.87 / CB, 1.0 + Fr) / lnBT;
  const double a2 = Fr < 0.12 ? 0.0072 + 0.1676 * Fr : std::pow(Fr, 1.5) * std::exp(-3.5 * Fr);
  const double a3 = 1.0 + 28.7 * trim_angle;
  t.wbar = 2.142 * std::cbrt(kyy) * std::sqrt(L / lambda) * (1.0 - 0.111 / CB * (lnBT - std::log(2.75))) *
           std::pow(CB / 0.65, 0.17) * (-1.377 * Fr * Fr + 1.157 * Fr + 0.618);
  double b1, d1;
  if (t.wbar < 1.0) {
    b1 = 11.0;
    d1 = 566.0 * std::pow(L * CB / B, -2.66);
  } else {
    b1 = -8.5;
    d1 = -566.0 * std::pow(L / B, -2.66) * (4.0 - 125.0 * trim_angle);
  }
  t.sigma_motion = 4.0 * a1 * a2 * a3 * std::pow(t.wbar, b1) * std::exp(b1 / d1 * (1.0 - std::pow(t.wbar, d1)));
  const double alpha_T = lol <= 2.5 ? 1.0 - std::exp(-4.0 * pi * (T / lambda - T / (2.5 * L))) : 0.0;
  const double E1 = std::atan(0.495 * B / s.entrance_length_m);
  t.sigma_reflection = 1.125 * (L / B) * alpha_T * std::sin(E1) * std::sin(E1) *
                       (1.0 + 2.0 * omega * s.speed_mps / g) * std::pow(0.87 / CB, 1.0 + 4.0 * std::sqrt(Fr));
  t.sigma = t.sigma_motion + t.sigma_reflection;
  return t;
}

}  // namespace propwave
