#pragma once
// A propeller's calm-water open-water curve K_T(J), K_Q(J), interpolated by monotone
// piecewise-cubic Hermite (core/interp). K_T = T / (rho n^2 D^4), K_Q = Q / (rho n^2 D^5),
// J = V_A / (n D), eta0 = J K_T / (2 pi K_Q).
#include <string>
#include <vector>

#include "propwave/core/interp.hpp"

namespace propwave {

class OpenWaterCurve {
 public:
  OpenWaterCurve() = default;
  // J strictly increasing and K_T strictly decreasing (else InputError naming origin and row).
  OpenWaterCurve(std::vector<double> J, std::vector<double> KT, std::vector<double> KQ,
                 std::string origin);

  double KT(double J) const { return kt_(J); }
  double KQ(double J) const { return kq_(J); }
  double eta0(double J) const;
  double J_min() const { return kt_.x_min(); }
  double J_max() const { return kt_.x_max(); }
  bool contains(double J) const { return kt_.contains(J, 1e-12); }
  const std::vector<double>& J() const { return kt_.x(); }
  const std::vector<double>& KT_points() const { return kt_.y(); }
  const std::vector<double>& KQ_points() const { return kq_.y(); }
  const std::string& origin() const { return origin_; }

 private:
  Interpolant1D kt_, kq_;
  std::string origin_;
};

}  // namespace propwave
