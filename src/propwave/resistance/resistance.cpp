#include "propwave/resistance/resistance.hpp"

#include <string>

#include "propwave/core/error.hpp"
#include "propwave/environment/water.hpp"
#include "propwave/waves/regular_wave.hpp"

namespace propwave {

SigmaAwTable::SigmaAwTable(std::vector<double> x, std::vector<double> y, std::string origin)
    : x_(std::move(x)), y_(std::move(y)), origin_(std::move(origin)) {
  if (x_.empty() || x_.size() != y_.size())
    throw InputError(origin_, "", "an empty table", "at least one (lambda_L, sigma_aw) row");
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1]))
      throw InputError(origin_, "row " + std::to_string(i + 1) + ", lambda_L",
                       std::to_string(x_[i]), "lambda/L strictly increasing");
}

double SigmaAwTable::sigma_aw(double lol) const {
  const double tol = 1e-9;
  if (lol < x_.front() - tol || lol > x_.back() + tol)
    throw InputError(origin_, "lambda/L", std::to_string(lol),
                     "a value inside the sigma_aw table's range [" + std::to_string(x_.front()) +
                         ", " + std::to_string(x_.back()) + "]");
  if (x_.size() == 1) return y_.front();
  return Interpolant1D(x_, y_, InterpMethod::linear)(lol);
}

double added_resistance_N(double sigma_aw, double rho, double g, double zeta_a, double beam,
                          double lpp) {
  return sigma_aw * rho * g * zeta_a * zeta_a * beam * beam / lpp;
}

ResistanceInWaves resistance_in_waves(double calm_N, double sigma_aw, const Water& water,
                                      const RegularWave& wave, double beam, double lpp) {
  ResistanceInWaves r;
  r.sigma_aw = sigma_aw;
  r.calm_N = calm_N;
  r.added_N = added_resistance_N(sigma_aw, water.density_kgpm3, water.gravity_mps2,
                                 wave.amplitude_m, beam, lpp);
  r.total_N = r.calm_N + r.added_N;
  return r;
}

}  // namespace propwave
