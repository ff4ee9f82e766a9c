#pragma once
// The project's one minimiser: Nelder-Mead downhill simplex (Nelder & Mead 1965, The Computer
// Journal 7(4)) with the standard coefficients (reflection 1, expansion 2, contraction 1/2,
// shrink 1/2), for small calibrations where the objective is smooth but has no gradient.
#include <Eigen/Core>
#include <functional>

namespace propwave {

struct MinimizeResult {
  Eigen::VectorXd x;
  double value = 0;
  int evaluations = 0;
  bool converged = false;
};

MinimizeResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                           const Eigen::VectorXd& start, const Eigen::VectorXd& step,
                           double ftol = 1e-8, int max_evaluations = 200);

}  // namespace propwave
