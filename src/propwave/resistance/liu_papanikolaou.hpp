#pragma once
// Empirical added resistance in head waves: Liu & Papanikolaou (2020), "Regression analysis
// of experimental data for added resistance in waves of arbitrary heading and development of
// a semi-empirical formula", Ocean Engineering 206, 107357 (the SNNM formula recommended in
// ITTC 7.5-04-01-01.1, 2021), evaluated for head waves (heading 180 deg):
//   sigma_aw = sigma_R + sigma_M,
//   sigma_M = 4 a1 a2 a3 wbar^b1 exp[(b1/d1)(1 - wbar^d1)]            (motion part)
//   sigma_R = (2.25/2)(L/B) alpha_T sin^2(E1) (1 + 2 omega Vs/g) (0.87/CB)^(1 + 4 sqrt(Fr))
//                                                                      (reflection part)
// with a1 = 60.3 CB^1.34 (4 kyy/L)^2 (0.87/CB)^(1+Fr) / ln(B/T), a2 = Fr^1.5 e^{-3.5 Fr}
// (Fr >= 0.12; 0.0072 + 0.1676 Fr below), a3 = 1 + 28.7 atan(|Ta - Tf|/L),
// wbar = 2.142 (kyy/L)^(1/3) sqrt(L/lambda) [1 - (0.111/CB)(ln(B/T) - ln 2.75)]
//        (CB/0.65)^0.17 (-1.377 Fr^2 + 1.157 Fr + 0.618),
// b1 = 11, d1 = 566 (L CB/B)^-2.66 for wbar < 1; b1 = -8.5, d1 = -566 (L/B)^-2.66 (4 - 125
// atan(|Ta - Tf|/L)) otherwise; alpha_T = 1 - exp(-4 pi (T/lambda - T/(2.5 L))) for
// lambda/L <= 2.5, else 0; E1 = atan(0.495 B / L_E), L_E the length of entrance.
#include <string>

#include "propwave/resistance/resistance.hpp"

namespace propwave {

struct LiuPapanikolaouShip {
  double lpp_m = 0, beam_m = 0, draft_m = 0;
  double trim_m = 0;             // T_aft - T_fwd
  double block_coefficient = 0;  // C_B
  double kyy_over_L = 0.25;
  double entrance_length_m = 0;  // L_E, FP to the forward end of the parallel middle body
  double speed_mps = 0;
  double gravity_mps2 = 9.80665;
};

struct LiuPapanikolaouTerms {
  double sigma = 0, sigma_motion = 0, sigma_reflection = 0, wbar = 0;
};

LiuPapanikolaouTerms liu_papanikolaou_head_waves(const LiuPapanikolaouShip& ship, double lambda_over_L);

class LiuPapanikolaouAddedResistance final : public AddedResistanceSource {
 public:
  explicit LiuPapanikolaouAddedResistance(LiuPapanikolaouShip ship);
  std::string name() const override { return "liu_papanikolaou"; }
  double sigma_aw(double lambda_over_L) const override {
    return liu_papanikolaou_head_waves(ship_, lambda_over_L).sigma;
  }
  const LiuPapanikolaouShip& ship() const { return ship_; }

 private:
  LiuPapanikolaouShip ship_;
};

}  // namespace propwave
