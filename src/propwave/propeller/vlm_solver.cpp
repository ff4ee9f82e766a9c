#include "propwave/propeller/vlm_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/core/parallel.hpp"
#include "propwave/kinematics/wake_field.hpp"
#include "propwave/propeller/geometry.hpp"

namespace propwave {

vlm::VlmSettings read_vlm_settings(const Settings& s) {
  vlm::VlmSettings v;
  v.radial = static_cast<int>(s.get_int_in("radial_panels", v.radial, 3, 80));
  v.chordwise = static_cast<int>(s.get_int_in("chordwise_panels", v.chordwise, 2, 40));
  v.core = s.get_double_in("core_D", v.core, 1e-6, 0.1);
  v.thickness = s.get_bool("thickness", v.thickness);
  v.viscous = s.get_bool("viscous", v.viscous);
  v.wake_alignment = s.get_string("wake_alignment", v.wake_alignment);
  if (v.wake_alignment != "momentum" && v.wake_alignment != "lifting_line" && v.wake_alignment != "inflow" &&
      v.wake_alignment != "force_free")
    throw InputError(s.origin(), s.where("wake_alignment"), "\"" + v.wake_alignment + "\"",
                     "\"lifting_line\", \"momentum\", \"force_free\" or \"inflow\"");
  v.leading_edge_suction = s.get_double_in("leading_edge_suction", v.leading_edge_suction, 0.0, 1.0);
  v.hub = s.get_string("hub", v.hub);
  if (v.hub != "none" && v.hub != "image") throw InputError(s.origin(), s.where("hub"), "\"" + v.hub + "\"", "\"none\" or \"image\"");
  v.wake_revolutions = s.get_double_in("wake_revolutions", v.wake_revolutions, 0.5, 50);
  v.near_rows = static_cast<int>(s.get_int_in("near_rows", v.near_rows, 2, 2000));
  v.rows_per_level = static_cast<int>(s.get_int_in("rows_per_level", v.rows_per_level, 2, 2000));
  v.steady_iterations = static_cast<int>(s.get_int_in("steady_iterations", v.steady_iterations, 1, 200));
  v.steady_tolerance = s.get_double_in("steady_tolerance", v.steady_tolerance, 0.0, 0.1);
  v.steady_wake_step_deg = s.get_double_in("steady_wake_step_deg", v.steady_wake_step_deg, 0.1, 30.0);
  v.steady_wake_first_step_deg = s.get_double_in("steady_wake_first_step_deg", v.steady_wake_first_step_deg, 0.01, 30.0);
  v.free_wake_revolutions = s.get_double_in("free_wake_revolutions", v.free_wake_revolutions, 0.05, 50);
  v.free_wake_core = s.get_double_in("free_wake_core_D", v.free_wake_core, 1e-5, 0.2);
  v.far_update_every = static_cast<int>(s.get_int_in("far_update_every", v.far_update_every, 1, 100));
  return v;
}

namespace {
const PropellerGeometry& geometry_of(const PropellerModel& m, const std::string& solver) {
  if (!m.geometry)
    throw InputError(m.name, "propeller.geometry", "missing",
                     "a blade geometry file (propeller.geometry in the case file) for solver " + solver);
  return *m.geometry;
}
}  // namespace

VlmSolver::VlmSolver(const Settings& settings, const PropellerModel& model)
    : settings_(read_vlm_settings(settings)),
      lattice_(vlm::build_lattice(geometry_of(model, "vlm"), settings_)) {}

vlm::SteadyResult VlmSolver::steady(double VA, double n, const Water& w) const {
  return vlm::solve_steady(lattice_, settings_, {VA, n, w.density_kgpm3, w.kinematic_viscosity_m2ps});
}

vlm::UnsteadyOutput VlmSolver::run_full(const SolverRequest& rq) const {
  const vlm::SteadyResult st = steady(rq.advance_speed_mps, rq.n_rps, rq.water);
  vlm::UnsteadyOutput out = vlm::run_unsteady(lattice_, settings_, rq, st);
  out.result.diagnostics["steady_KT"] = st.KT;
  out.result.diagnostics["steady_KQ"] = st.KQ;
  return out;
}

SolverResult VlmSolver::run(const SolverRequest& rq) const {
  vlm::UnsteadyOutput o = run_full(rq);
  o.result.history.blade_thrust = std::move(o.blade_thrust);
  return std::move(o.result);
}

namespace {
PropellerKinematics spin_only(const PropellerModel& model, double n) {
  PropellerMotionSpec spec;
  spec.n_rps = n;
  spec.sense = model.sense;
  return PropellerKinematics(spec);
}

// The time-domain lattice without motion in 'inflow' for 'revolutions' revolutions, the last
// one averaged: loads in the shaft frame.
ObliqueLoads last_revolution_means(const VlmSolver& solver, const PropellerModel& model, const PropellerKinematics& kin,
                                   const InflowField& inflow, double J, double n, const Water& water,
                                   double revolutions, double deg_per_step) {
  const double D = model.diameter_m;
  const SolverRequest rq{model, kin, inflow, water, n, J * n * D, {revolutions / n, deg_per_step / (360.0 * n)}};
  const vlm::UnsteadyOutput out = solver.run_full(rq);
  const auto& h = out.result.history;
  const double t0 = (revolutions - 1.0) / n;
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  int count = 0;
  double bmax = -1e300, bmin = 1e300;
  for (std::size_t i = 0; i < h.t.size(); ++i) {
    if (h.t[i] < t0 - 1e-12) continue;
    F += h.force[i];
    M += h.moment[i];
    ++count;
    bmax = std::max(bmax, out.blade_thrust[0][i]);
    bmin = std::min(bmin, out.blade_thrust[0][i]);
  }
  const double kt = water.density_kgpm3 * n * n * std::pow(D, 4);
  ObliqueLoads o;
  o.J = J;
  o.KF = F / (count * kt);
  o.KM = M / (count * kt * D);
  o.KT_blade_1P = 0.5 * (bmax - bmin) / kt;
  o.strip_circulation = out.strip_circulation_mean;
  return o;
}
}  // namespace

ObliqueLoads oblique_inflow(const VlmSolver& solver, const PropellerModel& model, double J, double mu,
                            double n, const Water& water, double revolutions, double deg_per_step) {
  const double D = model.diameter_m;
  const PropellerKinematics kin = spin_only(model, n);
  const UniformStream inflow(Eigen::Vector3d(-J * n * D, -mu * n * D, 0.0));
  ObliqueLoads o = last_revolution_means(solver, model, kin, inflow, J, n, water, revolutions, deg_per_step);
  o.crossflow = mu;
  // The crossflow frame: y along the water's crossflow (-y of the shaft frame here).
  const Eigen::Matrix3d to_cross = (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
  o.KF = to_cross * o.KF;
  o.KM = to_cross * o.KM;
  return o;
}

// The disc means of the surrogate in a wake field: a midpoint rule over the blades' annulus
// (rings weighted by r, equal angles), and the field's own means by the same rule.
struct VlmSurrogateSolver::DiscMeans {
  std::shared_ptr<const WakeField> field;
  double hub_ratio = 0;
  std::vector<Eigen::Vector2d> yz;  // the points' shaft-frame (y, z) / R: y = -r sin theta, z = r cos theta
  std::vector<double> weight;       // summing to 1
  double axial = 0;                 // the mean of u_x / V
  Eigen::Vector2d inplane{0, 0};    // the mean of (u_t e_t + u_r e_r) / V, shaft-frame (y, z)

  DiscMeans(std::shared_ptr<const WakeField> f, double hub) : field(std::move(f)), hub_ratio(hub) {
    constexpr int rings = 8, angles = 48;
    double sum = 0;
    for (int q = 0; q < rings; ++q) {
      const double r = hub + (q + 0.5) * (1.0 - hub) / rings;
      for (int a = 0; a < angles; ++a) {
        const double t = two_pi * (a + 0.5) / angles;
        yz.emplace_back(-r * std::sin(t), r * std::cos(t));
        weight.push_back(r);
        sum += r;
        const Eigen::Vector3d u = field->ratios(r, t);
        axial += r * u.x();
        inplane += r * (u.y() * Eigen::Vector2d(-std::cos(t), -std::sin(t)) + u.z() * Eigen::Vector2d(-std::sin(t), std::cos(t)));
      }
    }
    for (double& w : weight) w /= sum;
    axial /= sum;
    inplane /= sum;
  }

  // The disc mean of the water's velocity relative to the hub, shaft frame.
  Eigen::Vector3d relative(const InflowField& inflow, const PropellerState& st, double t, double R) const {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < yz.size(); ++i) {
      const Eigen::Vector3d p = st.hub + st.shaft_to_ship * Eigen::Vector3d(0.0, R * yz[i].x(), R * yz[i].y());
      m += weight[i] * inflow.velocity(p, t);
    }
    return st.shaft_to_ship.transpose() * (m - st.hub_velocity);
  }
};

SurrogateTableSettings read_surrogate_settings(const Settings& s) {
  SurrogateTableSettings t;
  t.J_min = s.get_double_in("J_min", t.J_min, 0.0, 2.0);
  t.J_max = s.get_double_in("J_max", t.J_max, 0.0, 2.5);
  t.J_step = s.get_double_in("J_step", t.J_step, 0.01, 1.0);
  t.crossflow_max = s.get_double_in("crossflow_max", t.crossflow_max, 0.0, 2.0);
  t.crossflow_steps = static_cast<int>(s.get_int_in("crossflow_steps", t.crossflow_steps, 1, 20));
  t.revolutions = s.get_double_in("revolutions", t.revolutions, 2.0, 100.0);
  t.degrees_per_step = s.get_double_in("degrees_per_step", t.degrees_per_step, 0.5, 30.0);
  t.reference_n_rps = s.get_double_in("reference_n_rps", t.reference_n_rps, 0.1, 1000.0);
  if (!(t.J_max > t.J_min)) throw InputError(s.origin(), s.where("J_max"), std::to_string(t.J_max), "J_max > J_min");
  return t;
}

void set_surrogate_settings(Settings& s, const SurrogateTableSettings& t) {
  s.set("J_min", t.J_min);
  s.set("J_max", t.J_max);
  s.set("J_step", t.J_step);
  s.set("crossflow_max", t.crossflow_max);
  s.set("crossflow_steps", static_cast<long long>(t.crossflow_steps));
  s.set("revolutions", t.revolutions);
  s.set("degrees_per_step", t.degrees_per_step);
  s.set("reference_n_rps", t.reference_n_rps);
}

VlmSurrogateSolver::VlmSurrogateSolver(const Settings& s, const PropellerModel& model, const SolverWake* wake) {
  const SurrogateTableSettings ts = read_surrogate_settings(s);
  const double nref = ts.reference_n_rps, revs = ts.revolutions, dps = ts.degrees_per_step;
  const VlmSolver solver(s, model);  // reads and checks the lattice settings
  if (wake && wake->field) wake_ = std::make_shared<const DiscMeans>(wake->field, wake->hub_ratio);
  for (double J = ts.J_min; J <= ts.J_max + 1e-9; J += ts.J_step) J_.push_back(J);
  for (int k = wake_ ? -ts.crossflow_steps : 0; k <= ts.crossflow_steps; ++k)
    mu_.push_back(ts.crossflow_max * k / ts.crossflow_steps);
  for (double m : mu_) mu2_.push_back(m * m);
  const Water water = fresh_water(15.0);
  const double D = model.diameter_m;
  // The table's points are independent runs of the (const, stateless) lattice: one per core.
  const std::size_t nm = mu_.size();
  table_.resize(J_.size() * nm);
  parallel_for(table_.size(), [&](std::size_t i) {
    const double J = J_[i / nm], mu = mu_[i % nm];
    if (!wake_) {
      table_[i] = oblique_inflow(solver, model, J, mu, nref, water, revs, dps);
      return;
    }
    const PropellerKinematics kin = spin_only(model, nref);
    const HullWakeStream field(wake_->field, J * nref * D / wake_->axial, J * nref * D, 0.5 * D, wake_->hub_ratio, kin,
                               std::nullopt);
    const ShiftedStream stream(field, Eigen::Vector3d(0.0, 0.0, mu * nref * D));
    table_[i] = last_revolution_means(solver, model, kin, stream, J, nref, water, revs, dps);
    table_[i].crossflow = mu;
  });
}

std::vector<SolverTable> VlmSurrogateSolver::tables() const {
  SolverTable t;
  t.name = "surrogate_table";
  t.columns = wake_ ? std::vector<std::string>{"J", "crossflow_z", "KFx", "KFy", "KFz", "KMx", "KMy", "KMz", "KT_blade_1P"}
                    : std::vector<std::string>{"J", "crossflow", "KFx", "KFy_c", "KFz_c", "KMx", "KMy_c", "KMz_c", "KT_blade_1P"};
  for (const ObliqueLoads& o : table_)
    t.rows.push_back({o.J, o.crossflow, o.KF.x(), o.KF.y(), o.KF.z(), o.KM.x(), o.KM.y(), o.KM.z(), o.KT_blade_1P});
  return {t};
}

double VlmSurrogateSolver::field_disc_mean_axial() const {
  return wake_ ? wake_->axial : std::numeric_limits<double>::quiet_NaN();
}

namespace {
// Interpolation weights on a grid: up to three nodes and their weights.
struct Stencil {
  std::array<std::size_t, 3> node{0, 0, 0};
  std::array<double, 3> weight{1, 0, 0};
  std::size_t size = 1;
};

// Linear between the bracketing nodes (extrapolated outside) of g at x.
Stencil linear(const std::vector<double>& g, double x) {
  Stencil s;
  if (g.size() == 1) return s;
  auto it = std::upper_bound(g.begin(), g.end(), x);
  const std::size_t i = it == g.begin() ? 0 : std::min<std::size_t>(static_cast<std::size_t>(it - g.begin()) - 1, g.size() - 2);
  const double w = (x - g[i]) / (g[i + 1] - g[i]);
  s.node = {i, i + 1, 0};
  s.weight = {1 - w, w, 0};
  s.size = 2;
  return s;
}

// Lagrange's quadratic through the three nodes nearest x (linear on a grid of two).
Stencil quadratic(const std::vector<double>& g, double x) {
  if (g.size() < 3) return linear(g, x);
  const Stencil b = linear(g, x);
  std::size_t first = b.node[0];
  if (first > 0 && (first + 2 >= g.size() || x - g[first] < g[first + 1] - x)) --first;
  first = std::min(first, g.size() - 3);
  Stencil s;
  s.size = 3;
  for (std::size_t a = 0; a < 3; ++a) {
    s.node[a] = first + a;
    double w = 1;
    for (std::size_t c = 0; c < 3; ++c)
      if (c != a) w *= (x - g[first + c]) / (g[first + a] - g[first + c]);
    s.weight[a] = w;
  }
  return s;
}
}  // namespace

ObliqueLoads VlmSurrogateSolver::lookup(double J, double mu) const {
  // In J: linear. In the crossflow:
  //  * a uniform stream: the axisymmetric propeller's thrust and torque are even in the
  //    crossflow, K(mu) = K(-mu), so they are interpolated linearly in mu^2 (exact for
  //    a + b mu^2; linear in mu, a curve of mu^2 is over-read between the nodes, by a (dmu)^2/4
  //    at the middle); the side forces and moments in the crossflow frame and the 1P thrust
  //    grow as |mu| and are interpolated linearly in mu.
  //  * a wake field: no symmetry (the field's own crossflow adds to mu); every quantity by
  //    Lagrange's quadratic through the three nearest crossflow nodes.
  const Stencil sj = linear(J_, J);
  Stencil even, odd;
  if (wake_) {
    even = odd = quadratic(mu_, mu);
  } else {
    even = linear(mu2_, mu * mu);
    odd = linear(mu_, mu);
  }
  const std::size_t nm = mu_.size();
  auto blend = [&](const Stencil& sm, auto get) -> decltype(get(table_[0])) {
    decltype(get(table_[0])) sum = 0.0 * get(table_[0]);
    for (std::size_t a = 0; a < sj.size; ++a)
      for (std::size_t b = 0; b < sm.size; ++b)
        sum += sj.weight[a] * sm.weight[b] * get(table_[sj.node[a] * nm + sm.node[b]]);
    return sum;
  };
  ObliqueLoads o;
  o.J = J;
  o.crossflow = mu;
  // The return types are the values' (Vector3d or double), so that no Eigen expression that
  // refers to a temporary outlives it.
  const Eigen::Vector3d F_even = blend(even, [](const ObliqueLoads& x) -> Eigen::Vector3d { return x.KF; });
  const Eigen::Vector3d M_even = blend(even, [](const ObliqueLoads& x) -> Eigen::Vector3d { return x.KM; });
  o.KF = blend(odd, [](const ObliqueLoads& x) -> Eigen::Vector3d { return x.KF; });
  o.KM = blend(odd, [](const ObliqueLoads& x) -> Eigen::Vector3d { return x.KM; });
  o.KF.x() = F_even.x();
  o.KM.x() = M_even.x();
  o.KT_blade_1P = blend(odd, [](const ObliqueLoads& x) -> double { return x.KT_blade_1P; });
  return o;
}

SolverResult VlmSurrogateSolver::run(const SolverRequest& rq) const {
  const double n = rq.n_rps, D = rq.propeller.diameter_m, rho = rq.water.density_kgpm3;
  const double kt = rho * n * n * std::pow(D, 4);
  SolverResult out;
  auto& h = out.history;
  std::size_t outside = 0, lateral = 0;
  constexpr double eps = 1e-9;  // a point on the table's edge is in it
  for (std::size_t i = 0; i <= rq.time.steps(); ++i) {
    const double t = std::min(static_cast<double>(i) * rq.time.dt_s, rq.time.t_end_s);
    const PropellerState st = rq.kinematics.at(t);
    h.t.push_back(t);
    if (wake_) {
      // The field's own means at this J are part of the table's point; the rest is the crossflow.
      const Eigen::Vector3d rel = wake_->relative(rq.inflow, st, t, 0.5 * D) / (n * D);
      const double J = -rel.x();
      const Eigen::Vector2d mu = Eigen::Vector2d(rel.y(), rel.z()) - J * wake_->inplane / wake_->axial;
      if (std::abs(mu.x()) > 1e-6) ++lateral;
      if (J < J_.front() - eps || J > J_.back() + eps || mu.y() < mu_.front() - eps || mu.y() > mu_.back() + eps) ++outside;
      const ObliqueLoads o = lookup(J, mu.y());
      h.force.push_back(o.KF * kt);
      h.moment.push_back(o.KM * kt * D);
      continue;
    }
    const Eigen::Vector3d rel_ship = rq.inflow.velocity(st.hub, t) - st.hub_velocity;
    const Eigen::Vector3d rel = st.shaft_to_ship.transpose() * rel_ship;  // shaft frame
    const double J = -rel.x() / (n * D);
    const Eigen::Vector2d c(rel.y(), rel.z());
    const double mu = c.norm() / (n * D);
    if (J < J_.front() - eps || J > J_.back() + eps || mu > mu_.back() + eps) ++outside;
    const ObliqueLoads o = lookup(J, mu);
    // Crossflow frame -> shaft frame: y_c along the crossflow direction c.
    const Eigen::Vector2d ey = mu > 1e-12 ? Eigen::Vector2d(c / c.norm()) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d ez(-ey.y(), ey.x());
    auto to_shaft = [&](const Eigen::Vector3d& v) {
      return Eigen::Vector3d(v.x(), v.y() * ey.x() + v.z() * ez.x(), v.y() * ey.y() + v.z() * ez.y());
    };
    h.force.push_back(to_shaft(o.KF) * kt);
    h.moment.push_back(to_shaft(o.KM) * kt * D);
  }
  out.diagnostics["samples_outside_table"] = static_cast<double>(outside);
  if (outside > 0) out.warnings.push_back(std::to_string(outside) + " samples outside the surrogate table (linear extrapolation)");
  if (lateral > 0)
    out.warnings.push_back(std::to_string(lateral) +
                           " samples with a lateral crossflow, which the surrogate's table in a wake field does not hold (taken as zero)");
  return out;
}

}  // namespace propwave
