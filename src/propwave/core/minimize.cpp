#include "propwave/core/minimize.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace propwave {

MinimizeResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                           const Eigen::VectorXd& x0, const Eigen::VectorXd& step, double ftol,
                           int max_eval) {
  const auto n = x0.size();
  std::vector<Eigen::VectorXd> p(static_cast<std::size_t>(n) + 1, x0);
  std::vector<double> y(static_cast<std::size_t>(n) + 1);
  for (Eigen::Index i = 0; i < n; ++i) p[static_cast<std::size_t>(i) + 1](i) += step(i);
  MinimizeResult r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    y[i] = f(p[i]);
    ++r.evaluations;
  }
  std::vector<std::size_t> idx(p.size());
  while (r.evaluations < max_eval) {
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return y[a] < y[b]; });
    const std::size_t best = idx.front(), worst = idx.back(), second = idx[idx.size() - 2];
    if (std::abs(y[worst] - y[best]) <= ftol * (std::abs(y[best]) + std::abs(y[worst]) + 1e-300)) {
      r.converged = true;
      break;
    }
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    for (std::size_t i : idx)
      if (i != worst) c += p[i];
    c /= static_cast<double>(n);
    const Eigen::VectorXd xr = c + (c - p[worst]);
    const double yr = f(xr);
    ++r.evaluations;
    if (yr < y[best]) {
      const Eigen::VectorXd xe = c + 2.0 * (c - p[worst]);
      const double ye = f(xe);
      ++r.evaluations;
      if (ye < yr) { p[worst] = xe; y[worst] = ye; }
      else { p[worst] = xr; y[worst] = yr; }
    } else if (yr < y[second]) {
      p[worst] = xr;
      y[worst] = yr;
    } else {
      const Eigen::VectorXd xc = c + 0.5 * (p[worst] - c);
      const double yc = f(xc);
      ++r.evaluations;
      if (yc < y[worst]) {
        p[worst] = xc;
        y[worst] = yc;
      } else {
        for (std::size_t i : idx) {
          if (i == best) continue;
          p[i] = p[best] + 0.5 * (p[i] - p[best]);
          y[i] = f(p[i]);
          ++r.evaluations;
        }
      }
    }
  }
  const auto it = std::min_element(y.begin(), y.end());
  r.x = p[static_cast<std::size_t>(it - y.begin())];
  r.value = *it;
  return r;
}

}  // namespace propwave
