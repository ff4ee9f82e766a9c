#include "propwave/propeller/vlm/steady.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/propeller/vlm/biot_savart.hpp"
#include "propwave/propeller/vlm/steady_wake.hpp"

namespace propwave::vlm {

double wake_induced_axial(double u0, double d, double R) { return u0 * (1.0 + d / std::sqrt(d * d + R * R)); }

double momentum_u0(double T, double VA, double R, double rho) {
  const double CT = T / (0.5 * rho * pi * R * R * VA * VA);
  if (!(CT > -1.0)) return 0.0;
  return 0.5 * VA * (std::sqrt(1.0 + CT) - 1.0);
}

namespace {

struct Loads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_visc = Eigen::Vector3d::Zero(), moment_visc = Eigen::Vector3d::Zero();
};

}  // namespace

SteadyResult solve_steady(const Lattice& L, const VlmSettings& s, const OperatingCondition& op) {
  const double VA = op.advance_speed_mps, n = op.n_rps, rho = op.density_kgpm3;
  if (!(n > 0) || !(VA >= 0)) throw InputError("vlm", "operating point", "V_A " + std::to_string(VA) + ", n " + std::to_string(n), "n > 0 and V_A >= 0");
  const int NM = L.rings_per_blade();
  const double delta = L.core, omega = two_pi * n;
  const Eigen::Vector3d w_vec(L.spin_sign * omega, 0, 0);
  // Inflow relative to the rotating blade, and the thickness sources' velocities.
  auto relative_inflow = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return Eigen::Vector3d(-VA, 0, 0) - w_vec.cross(p); };
  // Thickness: the other blades' source lattices (blockage). A blade's own source sheet
  // induces no normal velocity on its camber surface in the thin-wing limit, and lumped
  // point sources close to the control points would only add discretisation noise.
  const std::size_t own = L.src_pos.size() / static_cast<std::size_t>(L.Z);
  auto source_field = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t q = own; q < L.src_pos.size(); ++q) {
      const double r = L.r_mid[static_cast<std::size_t>(L.src_strip[q])];
      v += source_velocity(L.src_pos[q], std::hypot(VA, omega * r) * L.src_q_per_speed[q], p, delta);
    }
    return v;
  };
  std::vector<Eigen::Vector3d> vsrc(static_cast<std::size_t>(NM), Eigen::Vector3d::Zero());
  for (int k = 0; k < NM; ++k) vsrc[static_cast<std::size_t>(k)] = source_field(L.cp[static_cast<std::size_t>(k)]);
  // The hub image (VlmSettings::hub): every vortex segment's image, of opposite strength, at the
  // inverse points in the hub cylinder.
  const bool image = s.hub == "image";
  auto inverse = [&](const Eigen::Vector3d& p) { return hub_inverse(p, L.r_hub); };
  std::vector<std::array<Eigen::Vector3d, 6>> ring_image;
  if (image)
    for (const auto& q : L.ring) ring_image.push_back(hub_inverse(q, L.r_hub));
  // Bound influence (all blades, same strengths by symmetry): velocity vectors per unit ring strength.
  auto all_blades_ring = [&](int m, const Eigen::Vector3d& p) -> Eigen::Vector3d {  // ring m on every blade
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int b = 0; b < L.Z; ++b) {
      v += loop_velocity(L.ring[static_cast<std::size_t>(b * NM + m)], p, delta);
      if (image) v -= loop_velocity(ring_image[static_cast<std::size_t>(b * NM + m)], p, delta);
    }
    return v;
  };
  auto te_closure = [&](int b, int j, const Eigen::Vector3d& p) -> Eigen::Vector3d {
    Eigen::Vector3d v = te_closure_velocity(L, b, j, p, delta);
    if (image) v += te_closure_velocity(L, b, j, p, delta, true);
    return v;
  };
  std::vector<Eigen::Vector3d> Vb(static_cast<std::size_t>(NM * NM));
  for (int k = 0; k < NM; ++k)
    for (int m = 0; m < NM; ++m) Vb[static_cast<std::size_t>(k * NM + m)] = all_blades_ring(m, L.cp[static_cast<std::size_t>(k)]);
  // The force points: per ring of the key blade the midpoints of its two leading spanwise
  // segments (A -> Am -> B) and of its outer chordwise segment (B -> C), and the mid-chord
  // control points (section drag). The lattice's own velocity there per unit ring strength
  // (all blades' rings, and the trailing-edge closure on the strip's trailing ring) does not
  // change between the wake iterations: computed once, applied as a matrix product.
  std::vector<Eigen::Vector3d> fp;
  fp.reserve(static_cast<std::size_t>(3 * NM + L.N));
  for (int k = 0; k < NM; ++k) {
    const auto& q = L.ring[static_cast<std::size_t>(k)];
    fp.push_back(0.5 * (q[0] + q[1]));
    fp.push_back(0.5 * (q[1] + q[2]));
    fp.push_back(0.5 * (q[2] + q[3]));
  }
  for (int j = 0; j < L.N; ++j) fp.push_back(L.cp[static_cast<std::size_t>(j * L.M + L.M / 2)]);
  const auto NP = static_cast<Eigen::Index>(fp.size());
  Eigen::MatrixXd Fx(NP, NM), Fy(NP, NM), Fz(NP, NM);
  std::vector<Eigen::Vector3d> fp_base(fp.size());  // onset flow and the other blades' sources
  for (Eigen::Index q = 0; q < NP; ++q) {
    const Eigen::Vector3d& p = fp[static_cast<std::size_t>(q)];
    fp_base[static_cast<std::size_t>(q)] = relative_inflow(p) + source_field(p);
    for (int m = 0; m < NM; ++m) {
      Eigen::Vector3d v = all_blades_ring(m, p);
      if (m % L.M == L.M - 1)
        for (int b = 0; b < L.Z; ++b) v += te_closure(b, m / L.M, p);
      Fx(q, m) = v.x();
      Fy(q, m) = v.y();
      Fz(q, m) = v.z();
    }
  }
  SteadyResult res;
  res.J = VA / (n * L.D);
  // Axial induced velocity at the disc on each trailing line (zero before the first solution).
  // Start from the blades' geometric pitch (n P(r) - V_A), so that the first frozen wake leaves
  // along the blade surface instead of crossing the next blade at low J.
  std::vector<double> u_node(static_cast<std::size_t>(L.N) + 1, 0.0), ut_node(static_cast<std::size_t>(L.N) + 1, 0.0);
  if (s.wake_alignment != "inflow")
    for (int j = 0; j <= L.N; ++j) {
      u_node[static_cast<std::size_t>(j)] = std::max(0.0, n * L.node_pitch[static_cast<std::size_t>(j)] - VA);
    }
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(NM);
  const int iterations = s.wake_alignment == "inflow" ? 1 : std::max(1, s.steady_iterations);
  res.converged = s.wake_alignment == "inflow";  // the inflow's wake needs no alignment
  // "force_free": the trailing lines traced anew after every solution (steady_wake.hpp).
  const bool free_wake = s.wake_alignment == "force_free";
  FreeWake traced(L, s, VA, n);
  const double free_core = std::max(delta, s.free_wake_core * L.D);
  for (int it = 0; it < iterations; ++it) {
    // Wake: per strip, +leg(j+1) - leg(j) with the strip's trailing-edge circulation, all blades.
    std::vector<Eigen::Vector3d> Vw(static_cast<std::size_t>(NM * L.N), Eigen::Vector3d::Zero());
    std::vector<std::vector<SegmentSet>> legs_all(static_cast<std::size_t>(L.Z));
    const bool use_traced = traced.traced();
    std::vector<std::vector<Eigen::Vector3d>> first_lines;
    for (int b = 0; b < L.Z; ++b) {
      auto& legs = legs_all[static_cast<std::size_t>(b)];
      legs.resize(static_cast<std::size_t>(L.N) + 1);
      for (int j = 0; j <= L.N; ++j) {
        const std::vector<Eigen::Vector3d> pts =
            use_traced ? traced.line(b, j)
                       : frozen_wake_line(L, s, L.te[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)], VA, n,
                                          u_node[static_cast<std::size_t>(j)], ut_node[static_cast<std::size_t>(j)]);
        if (free_wake && !use_traced && b == 0) first_lines.push_back(pts);
        for (std::size_t p = 0; p + 1 < pts.size(); ++p) {
          legs[static_cast<std::size_t>(j)].add(pts[p], pts[p + 1], 1.0);
          if (image) legs[static_cast<std::size_t>(j)].add(inverse(pts[p]), inverse(pts[p + 1]), -1.0);
        }
      }
      for (int k = 0; k < NM; ++k) {
        std::vector<Eigen::Vector3d> vl(static_cast<std::size_t>(L.N) + 1);
        for (int j = 0; j <= L.N; ++j) vl[static_cast<std::size_t>(j)] = induced_velocity(legs[static_cast<std::size_t>(j)], L.cp[static_cast<std::size_t>(k)], delta);
        for (int j = 0; j < L.N; ++j) {
          // The wake sheet starts with spanwise segments that cancel the trailing-edge ring's
          // trailing segments (C -> Cm -> D): add D -> Cm -> C, then the two legs.
          Vw[static_cast<std::size_t>(k * L.N + j)] += vl[static_cast<std::size_t>(j) + 1] - vl[static_cast<std::size_t>(j)] +
                                                       te_closure(b, j, L.cp[static_cast<std::size_t>(k)]);
        }
      }
    }
    Eigen::MatrixXd A(NM, NM);
    Eigen::VectorXd rhs(NM);
    for (int k = 0; k < NM; ++k) {
      const Eigen::Vector3d& nk = L.normal[static_cast<std::size_t>(k)];
      for (int m = 0; m < NM; ++m) {
        Eigen::Vector3d v = Vb[static_cast<std::size_t>(k * NM + m)];
        if (m % L.M == L.M - 1) v += Vw[static_cast<std::size_t>(k * L.N + m / L.M)];
        A(k, m) = v.dot(nk);
      }
      rhs(k) = -(relative_inflow(L.cp[static_cast<std::size_t>(k)]) + vsrc[static_cast<std::size_t>(k)]).dot(nk);
    }
    gamma = A.partialPivLu().solve(rhs);
    // Kutta-Joukowski forces on the key blade's bound segments, with the velocity at each
    // segment's midpoint (the regularised kernel gives a segment no velocity on itself).
    Loads loads;
    std::vector<Eigen::Vector3d> V(static_cast<std::size_t>(NM));  // at the control points (drag)
    // The trailing lines with their strengths: line j of a blade carries the difference of the
    // trailing-edge circulations of strips j - 1 and j (one pass over every line).
    SegmentSet wake;
    for (int b = 0; b < L.Z; ++b)
      for (int j = 0; j <= L.N; ++j) {
        const double g = (j > 0 ? gamma((j - 1) * L.M + L.M - 1) : 0.0) - (j < L.N ? gamma(j * L.M + L.M - 1) : 0.0);
        const SegmentSet& leg = legs_all[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)];
        for (std::size_t e = 0; e < leg.size(); ++e)
          wake.add(Eigen::Vector3d(leg.ax[e], leg.ay[e], leg.az[e]), Eigen::Vector3d(leg.bx[e], leg.by[e], leg.bz[e]), g * static_cast<double>(leg.gamma[e]));
      }
    const Eigen::VectorXd vbx = Fx * gamma, vby = Fy * gamma, vbz = Fz * gamma;
    auto velocity_at = [&](int q) -> Eigen::Vector3d {  // force point q
      const auto qq = static_cast<std::size_t>(q);
      return fp_base[qq] + Eigen::Vector3d(vbx(q), vby(q), vbz(q)) + induced_velocity(wake, fp[qq], delta);
    };
    for (int j = 0; j < L.N; ++j)
      for (int i = 0; i < L.M; ++i) {
        const int k = j * L.M + i;
        const auto& q = L.ring[static_cast<std::size_t>(k)];
        // Spanwise segments at the ring's leading edge (A -> Am -> B): net strength gamma_i - gamma_{i-1}.
        const double g_span = gamma(k) - (i > 0 ? gamma(k - 1) : 0.0);
        for (int e = 0; e < 2; ++e) {
          const Eigen::Vector3d dl = q[static_cast<std::size_t>(e) + 1] - q[static_cast<std::size_t>(e)];
          const Eigen::Vector3d& mid = fp[static_cast<std::size_t>(3 * k + e)];
          Eigen::Vector3d F = rho * g_span * velocity_at(3 * k + e).cross(dl);
          if (i == 0 && s.leading_edge_suction < 1.0)  // the unrealised part of the suction
            F += (1.0 - s.leading_edge_suction) * leading_edge_suction_force(L, j, gamma(k), rho, dl.norm()) *
                 L.chordwise[static_cast<std::size_t>(k)];
          loads.force += F;
          loads.moment += mid.cross(F);
        }
        // Chordwise segment on the strip's outer side (B -> C): net strength gamma_j - gamma_{j+1}.
        const double g_side = gamma(k) - (j + 1 < L.N ? gamma(k + L.M) : 0.0);
        const Eigen::Vector3d dls = q[3] - q[2];
        const Eigen::Vector3d& mids = fp[static_cast<std::size_t>(3 * k + 2)];
        const Eigen::Vector3d Fs = rho * g_side * velocity_at(3 * k + 2).cross(dls);
        loads.force += Fs;
        loads.moment += mids.cross(Fs);
        if (i == L.M / 2) V[static_cast<std::size_t>(k)] = velocity_at(3 * NM + j);
      }
    if (s.viscous) {
      for (int j = 0; j < L.N; ++j) {
        const int k = j * L.M + L.M / 2;
        const Eigen::Vector3d v = V[static_cast<std::size_t>(k)];
        const double c = L.chord[static_cast<std::size_t>(j)], Vm = v.norm();
        const double cd = section_drag_coefficient(Vm * c / op.kinematic_viscosity_m2ps, L.t_c[static_cast<std::size_t>(j)]);
        const Eigen::Vector3d F = 0.5 * rho * Vm * cd * c * L.dr[static_cast<std::size_t>(j)] * v;  // along the relative flow
        loads.force_visc += F;
        loads.moment_visc += L.cp[static_cast<std::size_t>(k)].cross(F);
      }
    }
    const double Z = L.Z;
    const double T = Z * (loads.force.x() + loads.force_visc.x());
    const double Q = -L.spin_sign * Z * (loads.moment.x() + loads.moment_visc.x());
    const double kt = rho * n * n * std::pow(L.D, 4), kq = kt * L.D;
    const double KT_before = res.KT, KQ_before = res.KQ;
    res.thrust_N = T;
    res.torque_Nm = Q;
    res.KT = T / kt;
    res.KQ = Q / kq;
    res.iterations = it + 1;
    res.KT_history.push_back(res.KT);
    res.KT_viscous = Z * loads.force_visc.x() / kt;
    res.KQ_viscous = -L.spin_sign * Z * loads.moment_visc.x() / kq;
    // Wake alignment: the circumferential mean induced velocities of the current circulation
    // at each radius (lifting-line relations, e.g. Kerwin & Hadler 2010, ch. 4):
    // tangential u_t = Z Gamma / (4 pi r) at the disc, axial from the velocity triangle,
    // u_a (V_A + u_a) = u_t (omega r - u_t); trailing lines take the mean of their strips,
    // the tip line half of the outermost strip's; under-relaxed by one half.
    std::vector<double> ua(static_cast<std::size_t>(L.N)), uts(static_cast<std::size_t>(L.N));
    double u_mean = 0, r_sum = 0;
    for (int j = 0; j < L.N; ++j) {
      const double r = L.r_mid[static_cast<std::size_t>(j)];
      const double ut = L.Z * L.circulation_sign * gamma(j * L.M + L.M - 1) / (4.0 * pi * r);
      const double rhs2 = std::max(0.0, ut * (omega * r - ut));
      ua[static_cast<std::size_t>(j)] = 0.5 * (-VA + std::sqrt(VA * VA + 4.0 * rhs2));
      uts[static_cast<std::size_t>(j)] = ut;
      u_mean += ua[static_cast<std::size_t>(j)] * r * L.dr[static_cast<std::size_t>(j)];
      r_sum += r * L.dr[static_cast<std::size_t>(j)];
    }
    res.u0_mps = r_sum > 0 ? u_mean / r_sum : 0.0;  // replaced below for "momentum"
    auto node_value = [&](const std::vector<double>& strip, int j) {
      if (j == 0) return strip.front();
      if (j == L.N) return 0.5 * strip.back();
      return 0.5 * (strip[static_cast<std::size_t>(j) - 1] + strip[static_cast<std::size_t>(j)]);
    };
    // "momentum": every trailing line takes the actuator disc's u_disc = (V_A/2)(sqrt(1 + C_T) - 1).
    const double u_disc = VA > 0 ? std::max(0.0, momentum_u0(T, VA, L.R, rho)) : 0.0;
    // (The time-domain lattice convects its shed wake with it; "force_free" reports it too,
    // though its time domain convects with the traced lines' induced velocities instead.)
    if (s.wake_alignment == "momentum" || free_wake) res.u0_mps = u_disc;
    // Settled: this iteration's forces within the tolerance of the last one's (the wake is then
    // left as it was for them).
    if (it > 0 && std::abs(res.KT - KT_before) <= s.steady_tolerance * std::abs(res.KT) &&
        std::abs(res.KQ - KQ_before) <= s.steady_tolerance * std::abs(res.KQ)) {
      res.converged = true;
      break;
    }
    if (free_wake) {
      // The velocity at the wake's nodes: onset flow, all blades' rings, the whole wake and the
      // other blades' sources, the vortices seen through the core free_core.
      if (!traced.traced()) traced.start(std::move(first_lines));
      const SegmentSet bound = bound_segments(L, gamma, image);
      traced.align(
          [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
            return relative_inflow(p) + source_field(p) + induced_velocity(bound, p, free_core) + induced_velocity(wake, p, free_core);
          },
          relative_inflow, res.free_wake_age, res.free_wake_induced, res.free_wake_lines);
    }
    for (int j = 0; j <= L.N; ++j) {
      const double ua_target = s.wake_alignment == "momentum" ? u_disc : node_value(ua, j);
      u_node[static_cast<std::size_t>(j)] = 0.5 * (u_node[static_cast<std::size_t>(j)] + ua_target);
      ut_node[static_cast<std::size_t>(j)] = 0.5 * (ut_node[static_cast<std::size_t>(j)] + node_value(uts, j));
    }
  }
  if (!std::isfinite(res.KT) || !std::isfinite(res.KQ)) throw NumericalError("vlm steady: non-finite forces");
  res.eta0 = res.J * res.KT / (two_pi * res.KQ);
  res.gamma.assign(gamma.data(), gamma.data() + NM);
  for (int j = 0; j < L.N; ++j) res.strip_circulation.push_back(L.circulation_sign * gamma(j * L.M + L.M - 1));
  return res;
}

}  // namespace propwave::vlm
