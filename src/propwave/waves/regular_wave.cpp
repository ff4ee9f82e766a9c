#include "propwave/waves/regular_wave.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {

RegularWave head_wave(double length_m, double height_m, double ship_speed_mps, double g) {
  if (!(length_m > 0.0) || !std::isfinite(length_m))
    throw InputError("wave", "length_m", std::to_string(length_m), "a positive length");
  if (!(height_m >= 0.0) || !std::isfinite(height_m))
    throw InputError("wave", "height_m", std::to_string(height_m), "a non-negative height");
  RegularWave w;
  w.length_m = length_m;
  w.height_m = height_m;
  w.amplitude_m = 0.5 * height_m;
  w.wave_number = two_pi / length_m;
  w.omega0 = std::sqrt(g * w.wave_number);  // deep-water dispersion
  w.omega_e = w.omega0 + w.wave_number * ship_speed_mps;  // head seas, heading 180 deg
  w.encounter_period_s = two_pi / w.omega_e;
  return w;
}

double wave_elevation(const RegularWave& w, double x_m, double t_s) {
  return w.amplitude_m * std::sin(w.omega_e * t_s + w.wave_number * x_m);
}

Eigen::Vector3d orbital_velocity(const RegularWave& w, double x_m, double z_m, double t_s) {
  const double phase = w.omega_e * t_s + w.wave_number * x_m;
  const double a = w.amplitude_m * w.omega0 * std::exp(w.wave_number * std::min(z_m, 0.0));
  // u = d(phi)/dx, w = d(phi)/dz; at a crest (sin = 1) the water moves with the wave, -x.
  return {-a * std::sin(phase), 0.0, a * std::cos(phase)};
}

}  // namespace propwave
