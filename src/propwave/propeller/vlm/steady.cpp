#include "propwave/propeller/vlm/steady.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numeric>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/propeller/vlm/biot_savart.hpp"

namespace propwave::vlm {

double wake_induced_axial(double u0, double d, double R) { return u0 * (1.0 + d / std::sqrt(d * d + R * R)); }

double momentum_u0(double T, double VA, double R, double rho) {
  const double CT = T / (0.5 * rho * pi * R * R * VA * VA);
  if (!(CT > -1.0)) return 0.0;
  return 0.5 * VA * (std::sqrt(1.0 + CT) - 1.0);
}

namespace {

Eigen::Vector3d rotate_x(const Eigen::Vector3d& p, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {p.x(), c * p.y() - s * p.z(), s * p.y() + c * p.z()};
}

// A trailing line from the trailing-edge node p0 (blade frame) into the frozen wake. Its
// straight pieces span steady_wake_first_step_deg of the blade's turn at the trailing edge,
// growing by wake_step_growth a piece up to steady_wake_step_deg: the chord of a coarse piece
// just behind the trailing edge, where the last control point sits, passes inside the helix
// and lowered K_T by 1 % at 7.5 degrees (docs/validation.md section 6, "The steady wake's pieces").
constexpr double wake_step_growth = 1.1;
// The pieces' turns [rad], from the trailing edge to wake_revolutions.
std::vector<double> wake_pieces(const VlmSettings& s) {
  const double psi_end = s.wake_revolutions * two_pi, dpsi_max = s.steady_wake_step_deg * pi / 180.0;
  std::vector<double> out;
  double psi = 0, dpsi = std::min(dpsi_max, s.steady_wake_first_step_deg * pi / 180.0);
  while (psi < psi_end - 1e-9 * dpsi_max) {
    out.push_back(dpsi);
    psi += dpsi;
    dpsi = std::min(dpsi_max, wake_step_growth * dpsi);
  }
  return out;
}

std::vector<Eigen::Vector3d> wake_leg(const Lattice& L, const VlmSettings& s, const Eigen::Vector3d& p0,
                                      double VA, double n, double u0, double ut0) {
  const double omega = two_pi * n;
  std::vector<Eigen::Vector3d> pts{p0};
  const double r = std::hypot(p0.y(), p0.z());
  double x = p0.x(), angle = 0;
  for (const double dpsi : wake_pieces(s)) {
    const double dt = dpsi / omega;
    // Convection over the step with the inflow plus the mean induced velocities: axial u_a and
    // swirl u_t, both growing from their disc values to twice that far behind.
    const bool aligned = s.wake_alignment != "inflow";
    const double grow = aligned ? 1.0 + (-x) / std::sqrt(x * x + L.R * L.R) : 0.0;
    x -= (VA + u0 * grow) * dt;
    angle += (omega - (r > 0 ? ut0 * grow / r : 0.0)) * dt;
    const Eigen::Vector3d turned = rotate_x(p0, -L.spin_sign * angle);
    pts.push_back(Eigen::Vector3d(x, turned.y(), turned.z()));
  }
  return pts;
}

// Cylindrical velocity components (axial, radial, angular rate about x) of v at p.
Eigen::Vector3d cylindrical_rates(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  const double r = std::max(std::hypot(p.y(), p.z()), 1e-12);
  const double cy = p.y() / r, cz = p.z() / r;
  return {v.x(), v.y() * cy + v.z() * cz, (v.z() * cy - v.y() * cz) / r};
}

// "force_free": the key blade's trailing lines traced again through the velocities at their
// present nodes (the steady flow's streamlines in the blade frame, as in the full wake
// alignment of Tian & Kinnas 2012), piece by piece with each piece's time dpsi / omega and the
// mean of its two end nodes' rates, in cylindrical coordinates (a helix is traced exactly); no
// line comes closer to the axis than r_min. Beyond the first `aligned` pieces every line goes
// on as a helix at the radius it has reached, turning at its own mean angular rate over the
// aligned part's last `tail` nodes and moving aft at the mean axial rate of all the lines there
// (weighted by their radii at the trailing edge): line by line, the rolled-up tip lines' axial
// rates vary from one iteration to the next and the far wake with them (K_T wandered by 1 %;
// docs/validation.md section 6, "The force-free wake"). The new nodes replace the old ones by
// half the step (relaxation). Returns each line's rates beyond the aligned part.
std::vector<Eigen::Vector3d> retrace_free_wake(std::vector<std::vector<Eigen::Vector3d>>& legs,
                                               const std::vector<std::vector<Eigen::Vector3d>>& vel, const std::vector<double>& dt,
                                               std::size_t aligned, std::size_t tail, double r_min) {
  std::vector<std::vector<Eigen::Vector3d>> rate(legs.size());
  std::vector<Eigen::Vector3d> far(legs.size(), Eigen::Vector3d::Zero());
  double axial = 0, weight = 0;
  for (std::size_t j = 0; j < legs.size(); ++j) {
    for (std::size_t k = 0; k <= aligned; ++k) rate[j].push_back(cylindrical_rates(legs[j][k], vel[j][k]));
    for (std::size_t k = aligned + 1 - tail; k <= aligned; ++k) far[j] += rate[j][k] / static_cast<double>(tail);
    const double r = std::hypot(legs[j][0].y(), legs[j][0].z());
    axial += far[j].x() * r;
    weight += r;
  }
  for (std::size_t j = 0; j < legs.size(); ++j) {
    auto& P = legs[j];
    far[j].x() = axial / weight;
    far[j].y() = 0;  // no contraction beyond the aligned part
    double x = P[0].x(), r = std::hypot(P[0].y(), P[0].z()), phi = std::atan2(P[0].z(), P[0].y());
    std::vector<Eigen::Vector3d> Q{P[0]};
    for (std::size_t k = 0; k < dt.size(); ++k) {
      const Eigen::Vector3d w = k < aligned ? Eigen::Vector3d(0.5 * (rate[j][k] + rate[j][k + 1])) : far[j];
      x += w.x() * dt[k];
      r = std::max(r_min, r + w.y() * dt[k]);
      phi += w.z() * dt[k];
      Q.emplace_back(x, r * std::cos(phi), r * std::sin(phi));
    }
    for (std::size_t k = 1; k < P.size(); ++k) P[k] = 0.5 * (P[k] + Q[k]);
  }
  return far;
}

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
  // "force_free": the key blade's trailing lines, traced anew after every solution (the other
  // blades' are their copies turned by the blades' spacing), the first `free_pieces` pieces
  // through the velocities at their nodes.
  const bool free_wake = s.wake_alignment == "force_free";
  std::vector<std::vector<Eigen::Vector3d>> key_legs;
  const std::vector<double> pieces = wake_pieces(s);
  std::vector<double> piece_dt;
  std::size_t free_pieces = 0, free_tail = 1;
  for (const double dpsi : pieces) {
    piece_dt.push_back(dpsi / omega);
    if (std::accumulate(pieces.begin(), pieces.begin() + static_cast<std::ptrdiff_t>(free_pieces + 1), 0.0) <=
        s.free_wake_revolutions * two_pi + 1e-9)
      ++free_pieces;
  }
  free_pieces = std::max<std::size_t>(free_pieces, 1);
  for (double turn = 0; free_tail < free_pieces && turn < 0.25 * two_pi; ++free_tail) turn += pieces[free_pieces - free_tail];
  std::vector<double> turn(static_cast<std::size_t>(L.Z), 0.0);
  for (int b = 1; b < L.Z; ++b) turn[static_cast<std::size_t>(b)] = blade_turn(L, b);
  const double free_core = std::max(delta, s.free_wake_core * L.D);
  for (int it = 0; it < iterations; ++it) {
    // Wake: per strip, +leg(j+1) - leg(j) with the strip's trailing-edge circulation, all blades.
    std::vector<Eigen::Vector3d> Vw(static_cast<std::size_t>(NM * L.N), Eigen::Vector3d::Zero());
    std::vector<std::vector<SegmentSet>> legs_all(static_cast<std::size_t>(L.Z));
    const bool traced = free_wake && !key_legs.empty();
    for (int b = 0; b < L.Z; ++b) {
      auto& legs = legs_all[static_cast<std::size_t>(b)];
      legs.resize(static_cast<std::size_t>(L.N) + 1);
      for (int j = 0; j <= L.N; ++j) {
        std::vector<Eigen::Vector3d> pts;
        if (traced) {
          for (const auto& p : key_legs[static_cast<std::size_t>(j)]) pts.push_back(rotate_x(p, turn[static_cast<std::size_t>(b)]));
        } else {
          pts = wake_leg(L, s, L.te[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)], VA, n,
                         u_node[static_cast<std::size_t>(j)], ut_node[static_cast<std::size_t>(j)]);
          if (free_wake && b == 0) key_legs.push_back(pts);
        }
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
    // (The time-domain lattice convects its shed wake with it; "force_free" keeps that too.)
    if (s.wake_alignment == "momentum" || free_wake) res.u0_mps = u_disc;
    // Settled: this iteration's forces within the tolerance of the last one's (the wake is then
    // left as it was for them).
    if (it > 0 && std::abs(res.KT - KT_before) <= s.steady_tolerance * std::abs(res.KT) &&
        std::abs(res.KQ - KQ_before) <= s.steady_tolerance * std::abs(res.KQ)) {
      res.converged = true;
      break;
    }
    if (free_wake) {
      // The velocity at the key blade's wake nodes: onset flow, all blades' rings (with the
      // trailing-edge closures), the whole wake and the other blades' sources, the vortices
      // seen through the core free_core.
      SegmentSet bound;
      for (int b = 0; b < L.Z; ++b)
        for (int m = 0; m < NM; ++m) {
          const auto& q = L.ring[static_cast<std::size_t>(b * NM + m)];
          for (std::size_t e = 0; e < 6; ++e) {
            bound.add(q[e], q[(e + 1) % 6], gamma(m));
            if (image) bound.add(hub_inverse(q[e], L.r_hub), hub_inverse(q[(e + 1) % 6], L.r_hub), -gamma(m));
          }
          if (m % L.M == L.M - 1) {
            const auto& te = L.te[static_cast<std::size_t>(b)];
            const auto jj = static_cast<std::size_t>(m / L.M);
            const std::array<Eigen::Vector3d, 3> c{te[jj], L.te_mid[static_cast<std::size_t>(b)][jj], te[jj + 1]};
            for (std::size_t e = 0; e < 2; ++e) {
              bound.add(c[e], c[e + 1], gamma(m));
              if (image) bound.add(hub_inverse(c[e], L.r_hub), hub_inverse(c[e + 1], L.r_hub), -gamma(m));
            }
          }
        }
      std::vector<std::vector<Eigen::Vector3d>> vel(key_legs.size());
      for (std::size_t j = 0; j < key_legs.size(); ++j)
        for (std::size_t k = 0; k <= free_pieces; ++k) {
          const Eigen::Vector3d& p = key_legs[j][k];
          vel[j].push_back(relative_inflow(p) + source_field(p) + induced_velocity(bound, p, free_core) +
                           induced_velocity(wake, p, free_core));
        }
      // The induced velocities along the lines by age, for the time domain (SteadyResult):
      // the node's velocity less the onset flow in the blade frame, cylindrical; beyond the
      // aligned part, the far helix's rates less the onset flow's (-V_A, 0, -spin omega).
      res.free_wake_age.assign(1, 0.0);
      for (const double t : piece_dt) res.free_wake_age.push_back(res.free_wake_age.back() + t);
      res.free_wake_induced.assign(key_legs.size(), {});
      for (std::size_t j = 0; j < key_legs.size(); ++j)
        for (std::size_t k = 0; k <= free_pieces; ++k) {
          const Eigen::Vector3d& p = key_legs[j][k];
          const Eigen::Vector3d c = cylindrical_rates(p, vel[j][k] - relative_inflow(p));
          res.free_wake_induced[j].emplace_back(c.x(), c.y(), c.z() * std::max(std::hypot(p.y(), p.z()), 1e-12));
        }
      res.free_wake_lines = key_legs;
      // With the hub's image the lines stay outside the hub, whose surface is a stream surface.
      const auto far = retrace_free_wake(key_legs, vel, piece_dt, free_pieces, free_tail, image ? L.r_hub : 1e-6 * L.R);
      for (std::size_t j = 0; j < key_legs.size(); ++j)
        for (std::size_t k = free_pieces + 1; k < key_legs[j].size(); ++k)
          res.free_wake_induced[j].emplace_back(far[j].x() + VA, 0.0,
                                                (far[j].z() + L.spin_sign * omega) * std::hypot(key_legs[j][k].y(), key_legs[j][k].z()));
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
