#include "propwave/propeller/open_water_curve.hpp"

#include <cmath>
#include <sstream>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"

namespace propwave {
namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

OpenWaterCurve::OpenWaterCurve(std::vector<double> J, std::vector<double> KT,
                               std::vector<double> KQ, std::string origin)
    : origin_(std::move(origin)) {
  if (J.size() < 2 || J.size() != KT.size() || J.size() != KQ.size())
    throw InputError(origin_, "", std::to_string(J.size()) + " rows",
                     "at least two rows of J, KT, KQ");
  for (std::size_t i = 0; i < J.size(); ++i) {
    if (!std::isfinite(J[i]) || !std::isfinite(KT[i]) || !std::isfinite(KQ[i]))
      throw InputError(origin_, "data row " + std::to_string(i + 1), "a non-finite value",
                       "finite J, KT, KQ");
    if (i == 0) continue;
    if (!(J[i] > J[i - 1]))
      throw InputError(origin_, "data row " + std::to_string(i + 1) + ", column J", num(J[i]),
                       "J strictly increasing (previous row has " + num(J[i - 1]) + ")");
    if (!(KT[i] < KT[i - 1]))
      throw InputError(origin_, "data row " + std::to_string(i + 1) + ", column KT", num(KT[i]),
                       "KT strictly decreasing with J (previous row has " + num(KT[i - 1]) +
                           ")");
  }
  kt_ = Interpolant1D(J, KT, InterpMethod::pchip);
  kq_ = Interpolant1D(std::move(J), std::move(KQ), InterpMethod::pchip);
}

double OpenWaterCurve::eta0(double J) const { return J * KT(J) / (two_pi * KQ(J)); }

}  // namespace propwave
