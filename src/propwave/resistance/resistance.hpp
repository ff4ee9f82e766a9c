#pragma once
// Resistance in waves (method.md step 3): R = R_c + R_w,
// R_w = sigma_aw rho g zeta_a^2 B^2 / L (the usual non-dimensional added resistance,
// e.g. ITTC 7.5-02-07-02.2, sec. 2.3).
#include <string>
#include <vector>

#include "propwave/core/interp.hpp"

namespace propwave {

struct Water;
struct RegularWave;

class AddedResistanceSource {
 public:
  virtual ~AddedResistanceSource() = default;
  virtual std::string name() const = 0;
  // sigma_aw at lambda/L; throws InputError outside its range.
  virtual double sigma_aw(double lambda_over_L) const = 0;
};

// sigma_aw tabulated over lambda/L, interpolated linearly, no extrapolation.
class SigmaAwTable final : public AddedResistanceSource {
 public:
  SigmaAwTable(std::vector<double> lambda_over_L, std::vector<double> sigma, std::string origin);
  std::string name() const override { return "table"; }
  double sigma_aw(double lambda_over_L) const override;

 private:
  std::vector<double> x_, y_;
  std::string origin_;
};

struct ResistanceInWaves {
  double sigma_aw = 0;
  double calm_N = 0;   // R_c
  double added_N = 0;  // R_w
  double total_N = 0;  // R
};

double added_resistance_N(double sigma_aw, double rho, double g, double zeta_a, double beam,
                          double lpp);

ResistanceInWaves resistance_in_waves(double calm_N, double sigma_aw, const Water& water,
                                      const RegularWave& wave, double beam, double lpp);

}  // namespace propwave
