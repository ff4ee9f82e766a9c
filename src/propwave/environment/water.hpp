#pragma once
// Water properties at atmospheric pressure.
#include <string>

namespace propwave {

struct Water {
  double density_kgpm3 = 0.0;             // rho
  double kinematic_viscosity_m2ps = 0.0;  // nu
  double gravity_mps2 = 0.0;              // g
};

// Fresh (pure) water at temperature T [deg C], valid 0..40 C.
// Density: Bigg (1967) SMOW polynomial as used in UNESCO EOS-80 (Millero & Poisson 1981).
// Dynamic viscosity: Kestin, Sokolov & Wakeham (1978), J. Phys. Chem. Ref. Data 7(3).
Water fresh_water(double temperature_C);

// Sea water at temperature T [deg C] and practical salinity S [g/kg] (default 35).
// Density: UNESCO EOS-80 one-atmosphere equation (Millero & Poisson 1981).
// Viscosity: pure-water value times (1 + A S + B S^2), Sharqawy, Lienhard & Zubair (2010),
// Desalination and Water Treatment 16, eq. (22), S in kg/kg.
Water sea_water(double temperature_C, double salinity_gpkg = 35.0);

}  // namespace propwave
