#include "propwave/propeller/solver.hpp"

#include <cmath>

#include "propwave/core/error.hpp"
#include "propwave/propeller/quasi_steady.hpp"

namespace propwave {

std::size_t TimeGrid::steps() const {
  if (!(dt_s > 0.0) || !(t_end_s > 0.0)) return 0;
  return static_cast<std::size_t>(std::ceil(t_end_s / dt_s - 1e-9));
}

std::vector<double> ForceHistory::thrust() const {
  std::vector<double> out;
  out.reserve(force.size());
  for (const auto& f : force) out.push_back(f.x());
  return out;
}

std::vector<double> ForceHistory::torque(RotationSense sense) const {
  const double s = sense == RotationSense::right_handed ? 1.0 : -1.0;
  std::vector<double> out;
  out.reserve(moment.size());
  for (const auto& m : moment) out.push_back(-s * m.x());
  return out;
}

std::vector<std::string> solver_names() { return {"quasi-steady"}; }

std::unique_ptr<PropellerSolver> make_solver(const std::string& name, const Settings& settings) {
  if (name == "quasi-steady") return std::make_unique<QuasiSteadySolver>(settings);
  std::string list;
  for (const auto& n : solver_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(settings.origin(), "solver.name", "\"" + name + "\"", "one of " + list);
}

}  // namespace propwave
