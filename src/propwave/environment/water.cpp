#include "propwave/environment/water.hpp"

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {
namespace {

void check_temperature(double t) {
  if (!(t >= 0.0 && t <= 40.0))
    throw InputError("water", "temperature_C", std::to_string(t), "0 to 40 deg C");
}

double smow_density(double t) {
  return 999.842594 + t * (6.793952e-2 + t * (-9.095290e-3 +
                      t * (1.001685e-4 + t * (-1.120083e-6 + t * 6.536332e-9))));
}

double pure_water_dynamic_viscosity(double t) {
  const double mu20 = 1.002e-3;  // Pa s at 20 C
  const double log_ratio = (1.1709 * (20.0 - t) - 1.827e-3 * (t - 20.0) * (t - 20.0)) / (t + 89.93);
  return mu20 * std::pow(10.0, log_ratio);
}

}  // namespace

Water fresh_water(double t) {
  check_temperature(t);
  const double rho = smow_density(t);
  return {rho, pure_water_dynamic_viscosity(t) / rho, standard_gravity};
}

Water sea_water(double t, double s) {
  check_temperature(t);
  if (!(s >= 0.0 && s <= 42.0))
    throw InputError("water", "salinity_gpkg", std::to_string(s), "0 to 42 g/kg");
  const double a = 8.24493e-1 + t * (-4.0899e-3 + t * (7.6438e-5 + t * (-8.2467e-7 + t * 5.3875e-9)));
  const double b = -5.72466e-3 + t * (1.0227e-4 - t * 1.6546e-6);
  const double c = 4.8314e-4;
  const double rho = smow_density(t) + a * s + b * s * std::sqrt(s) + c * s * s;
  const double sk = s * 1e-3;
  const double A = 1.541 + 1.998e-2 * t - 9.52e-5 * t * t;
  const double B = 7.974 - 7.561e-2 * t + 4.724e-4 * t * t;
  const double mu = pure_water_dynamic_viscosity(t) * (1.0 + A * sk + B * sk * sk);
  return {rho, mu / rho, standard_gravity};
}

}  // namespace propwave
