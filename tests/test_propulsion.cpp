// Open-water curve and the self-propulsion balance (method.md step 4).
#include <gtest/gtest.h>

#include <cmath>

#include "propwave/core/error.hpp"
#include "propwave/propulsion/self_propulsion.hpp"

using namespace propwave;

namespace {
OpenWaterCurve kp505_like() {
  // A smooth, KP505-like curve (not the reference data; the validation tests use that).
  std::vector<double> J, KT, KQ;
  for (int i = 0; i <= 8; ++i) {
    const double j = 0.1 + 0.1 * i;
    J.push_back(j);
    KT.push_back(0.48 - 0.37 * j - 0.11 * j * j);
    KQ.push_back(0.069 - 0.047 * j - 0.014 * j * j);
  }
  return OpenWaterCurve(J, KT, KQ, "test curve");
}

SelfPropulsionInput reference_input(double R) {
  SelfPropulsionInput in;
  in.resistance_N = R;
  in.thrust_deduction = 0.1599;
  in.wake_fraction = 0.2071;
  in.ship_speed_mps = 2.196;
  in.diameter_m = 0.25;
  in.density_kgpm3 = 999.1;
  return in;
}
}  // namespace

TEST(OpenWaterCurve, RejectsNonMonotonicTables) {
  EXPECT_THROW(OpenWaterCurve({0.1, 0.3, 0.2}, {0.4, 0.3, 0.2}, {0.06, 0.05, 0.04}, "x"), InputError);
  EXPECT_THROW(OpenWaterCurve({0.1, 0.2, 0.3}, {0.4, 0.41, 0.2}, {0.06, 0.05, 0.04}, "x"), InputError);
}

TEST(OpenWaterCurve, EfficiencyDefinition) {
  const OpenWaterCurve c = kp505_like();
  const double J = 0.55;
  EXPECT_NEAR(c.eta0(J), J * c.KT(J) / (2 * M_PI * c.KQ(J)), 1e-15);
}

TEST(SelfPropulsion, SatisfiesTheThrustBalance) {
  const OpenWaterCurve c = kp505_like();
  const auto in = reference_input(151.2);
  const SelfPropulsionPoint p = solve_self_propulsion(c, in);
  const double T = c.KT(p.J) * in.density_kgpm3 * p.n_rps * p.n_rps * std::pow(in.diameter_m, 4);
  EXPECT_NEAR((1 - in.thrust_deduction) * T, in.resistance_N, 1e-9);
  EXPECT_NEAR(p.J, (1 - in.wake_fraction) * in.ship_speed_mps / (p.n_rps * in.diameter_m), 1e-12);
  EXPECT_NEAR(p.advance_speed_mps, 0.7929 * 2.196, 1e-12);
}

TEST(SelfPropulsion, HigherResistanceNeedsHigherRateAndLowerJ) {
  const OpenWaterCurve c = kp505_like();
  const auto lo = solve_self_propulsion(c, reference_input(100.0));
  const auto hi = solve_self_propulsion(c, reference_input(300.0));
  EXPECT_GT(hi.n_rps, lo.n_rps);
  EXPECT_LT(hi.J, lo.J);
}

TEST(SelfPropulsion, NoBalanceInsideTheTableIsAClearError) {
  const OpenWaterCurve c = kp505_like();
  try {
    (void)solve_self_propulsion(c, reference_input(50000.0));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test curve"), std::string::npos) << m;
    EXPECT_NE(m.find("R = 50000"), std::string::npos) << m;
    EXPECT_NE(m.find("extend the open-water table"), std::string::npos) << m;
  }
}
