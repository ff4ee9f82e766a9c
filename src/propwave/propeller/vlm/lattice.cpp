#include "propwave/propeller/vlm/lattice.hpp"

#include <algorithm>
#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/propeller/vlm/biot_savart.hpp"

namespace propwave::vlm {

Eigen::Vector3d hub_inverse(const Eigen::Vector3d& p, double r_hub) {
  const double r2 = p.y() * p.y() + p.z() * p.z(), r_min = 1e-6 * r_hub;
  if (r2 < r_min * r_min) {
    // On the axis or next to it (a pitching propeller's old wake can cross the axis of now): the
    // image belongs at infinity; 1e6 hub radii out it induces nothing that matters.
    const double r = std::sqrt(r2);
    return {p.x(), r > 0 ? r_hub / r_min * r_hub * p.y() / r : r_hub / r_min * r_hub, r > 0 ? r_hub / r_min * r_hub * p.z() / r : 0.0};
  }
  const double f = r_hub * r_hub / r2;
  return {p.x(), f * p.y(), f * p.z()};
}

double section_drag_coefficient(double re, double t_c) {
  re = std::max(re, 1e5);
  // ITTC 1978 performance prediction method (7.5-02-03-01.4, sec. 2.4.2): propeller blade
  // section drag C_D = 2 (1 + 2 t/c) (0.044 / Re^(1/6) - 5 / Re^(2/3)).
  return 2.0 * (1.0 + 2.0 * t_c) * (0.044 / std::pow(re, 1.0 / 6.0) - 5.0 / std::pow(re, 2.0 / 3.0));
}

double leading_edge_suction_force(const Lattice& L, int strip, double gamma_leading, double rho, double span) {
  const double c = L.chord[static_cast<std::size_t>(strip)], e = 1.0 + std::cos(pi / (2.0 * L.M));
  return rho * L.M * L.M * gamma_leading * gamma_leading / (pi * c * e * e) * span;
}

Eigen::Vector3d te_closure_velocity(const Lattice& L, int blade, int strip, const Eigen::Vector3d& p, double delta,
                                    bool hub_image) {
  const auto& te = L.te[static_cast<std::size_t>(blade)];
  std::array<Eigen::Vector3d, 3> q{te[static_cast<std::size_t>(strip)], L.te_mid[static_cast<std::size_t>(blade)][static_cast<std::size_t>(strip)],
                                   te[static_cast<std::size_t>(strip) + 1]};
  if (hub_image) q = hub_inverse(q, L.r_hub);
  const Eigen::Vector3d v = segment_velocity(q[0], q[1], p, delta) + segment_velocity(q[1], q[2], p, delta);
  return hub_image ? Eigen::Vector3d(-v) : v;
}

double blade_turn(const Lattice& L, int blade) {
  const auto jm = static_cast<std::size_t>(L.N / 2);
  const Eigen::Vector3d& p0 = L.te[0][jm];
  const Eigen::Vector3d& pb = L.te[static_cast<std::size_t>(blade)][jm];
  return std::atan2(pb.z(), pb.y()) - std::atan2(p0.z(), p0.y());
}

Lattice build_lattice(const PropellerGeometry& g, const VlmSettings& s) {
  if (s.radial < 3 || s.chordwise < 2)
    throw InputError("vlm", "radial_panels, chordwise_panels", std::to_string(s.radial) + ", " + std::to_string(s.chordwise),
                     "at least 3 radial and 2 chordwise panels");
  Lattice L;
  L.Z = g.blades();
  L.N = s.radial;
  L.M = s.chordwise;
  L.R = g.radius();
  L.D = g.diameter();
  L.r_hub = g.hub_radius();
  L.spin_sign = g.sense() == RotationSense::right_handed ? 1.0 : -1.0;
  const double h = g.hub_ratio();
  std::vector<double> rn(static_cast<std::size_t>(L.N) + 1), sn(static_cast<std::size_t>(L.M) + 1);
  // Cosine spacing blended half-and-half with uniform spacing: finer at the root and the tip,
  // without strips thinner than the vortex core; the tip vortex sits a quarter of the last
  // strip inside the tip (Kerwin's inset for chords that vanish at the tip).
  const double beta = 0.5;
  for (int j = 0; j <= L.N; ++j) {
    const double u = static_cast<double>(j) / L.N;
    rn[static_cast<std::size_t>(j)] = (1.0 - beta) * u + beta * 0.5 * (1.0 - std::cos(pi * u));
  }
  const double last = rn[static_cast<std::size_t>(L.N)] - rn[static_cast<std::size_t>(L.N) - 1];
  for (auto& r : rn) r = h + (1.0 - h) * r / (1.0 + 0.25 * last) ;
  for (int i = 0; i <= L.M; ++i) sn[static_cast<std::size_t>(i)] = 0.5 * (1.0 - std::cos(pi * i / L.M));
  // Chordwise layout of Lan (1974), "A quasi-vortex-lattice method in thin wing theory",
  // J. Aircraft 11(9), as used in propeller lattices (Kerwin & Lee 1978): spanwise vortices at
  // s_k = (1 - cos((2k - 1) pi / 2M)) / 2, control points at s_k = (1 - cos(k pi / M)) / 2,
  // k = 1..M; the last control point lies on the trailing edge, where the wake starts. It gives
  // the exact two-dimensional lift and moment of thin sections for any camber.
  std::vector<double> edge(static_cast<std::size_t>(L.M) + 1), cps(static_cast<std::size_t>(L.M));
  for (int k = 1; k <= L.M; ++k) {
    edge[static_cast<std::size_t>(k) - 1] = 0.5 * (1.0 - std::cos((2.0 * k - 1.0) * pi / (2.0 * L.M)));
    cps[static_cast<std::size_t>(k) - 1] = 0.5 * (1.0 - std::cos(k * pi / L.M));
  }
  edge[static_cast<std::size_t>(L.M)] = 1.0;
  for (int j = 0; j <= L.N; ++j) L.node_pitch.push_back(g.pitch(rn[static_cast<std::size_t>(j)]));
  for (int j = 0; j < L.N; ++j) {
    const double r0 = rn[static_cast<std::size_t>(j)], r1 = rn[static_cast<std::size_t>(j) + 1], rm = 0.5 * (r0 + r1);
    L.r_mid.push_back(rm * L.R);
    L.dr.push_back((r1 - r0) * L.R);
    L.chord.push_back(g.chord(rm));
    L.t_c.push_back(g.t0_c(rm));
  }
  const std::size_t nr = static_cast<std::size_t>(L.rings());
  L.ring.resize(nr);
  L.cp.resize(nr);
  L.normal.resize(nr);
  L.chordwise.resize(nr);
  L.area.resize(nr);
  L.te.assign(static_cast<std::size_t>(L.Z), std::vector<Eigen::Vector3d>(static_cast<std::size_t>(L.N) + 1));
  L.te_mid.assign(static_cast<std::size_t>(L.Z), std::vector<Eigen::Vector3d>(static_cast<std::size_t>(L.N)));
  const double s_te = edge[static_cast<std::size_t>(L.M)];
  for (int b = 0; b < L.Z; ++b) {
    for (int j = 0; j <= L.N; ++j) L.te[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)] = g.camber_point(rn[static_cast<std::size_t>(j)], s_te, b);
    for (int j = 0; j < L.N; ++j) {
      const double r0 = rn[static_cast<std::size_t>(j)], r1 = rn[static_cast<std::size_t>(j) + 1], rm = 0.5 * (r0 + r1);
      L.te_mid[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)] = g.camber_point(rm, s_te, b);
      for (int i = 0; i < L.M; ++i) {
        const auto k = static_cast<std::size_t>(L.index(b, j, i));
        const double e0 = edge[static_cast<std::size_t>(i)], e1 = edge[static_cast<std::size_t>(i) + 1];
        L.ring[k] = {g.camber_point(r0, e0, b), g.camber_point(rm, e0, b), g.camber_point(r1, e0, b),
                     g.camber_point(r1, e1, b), g.camber_point(rm, e1, b), g.camber_point(r0, e1, b)};
        L.cp[k] = g.camber_point(rm, cps[static_cast<std::size_t>(i)], b);
        L.normal[k] = g.camber_normal(rm, cps[static_cast<std::size_t>(i)], b);
        const auto& q = L.ring[k];
        // Two quadrilaterals, root side A Am Cm D and tip side Am B C Cm.
        L.area[k] = 0.5 * ((q[4] - q[0]).cross(q[5] - q[1])).norm() + 0.5 * ((q[3] - q[1]).cross(q[4] - q[2])).norm();
        const Eigen::Vector3d along = q[4] - q[1];  // at the control point's radius
        L.chordwise[k] = (along - along.dot(L.normal[k]) * L.normal[k]).normalized();
        if (s.thickness) {
          const double sa = sn[static_cast<std::size_t>(i)], sb = sn[static_cast<std::size_t>(i) + 1];
          const double c = g.chord(rm), t0 = g.t0_c(rm) * c;
          const double dt = t0 * (g.thickness_at(rm, sb) - g.thickness_at(rm, sa));
          L.src_pos.push_back(g.camber_point(rm, 0.5 * (sa + sb), b));
          L.src_q_per_speed.push_back(dt * (r1 - r0) * L.R);
          L.src_strip.push_back(j);
        }
      }
    }
  }
  // The rings' orientation against their suction-side normals, the same on every ring.
  int along = 0;
  for (std::size_t k = 0; k < L.ring.size(); ++k) {
    const auto& q = L.ring[k];
    Eigen::Vector3d a = Eigen::Vector3d::Zero();  // twice the polygon's vector area
    for (std::size_t e = 0; e < 6; ++e) a += q[e].cross(q[(e + 1) % 6]);
    if (a.dot(L.normal[k]) > 0) ++along;
  }
  const auto rings = static_cast<int>(L.ring.size());
  if (along != 0 && along != rings) {
    // Rings that turn against the others: the blade surface folds over itself (a chord, skew or
    // rake that changes too abruptly between two sections), which is the geometry's fault.
    const int folded = std::min(along, rings - along);
    throw InputError(g.name(), "blade surface", std::to_string(folded) + " of " + std::to_string(rings) + " lattice rings folded",
                     "a blade surface that does not fold over itself (chord, skew and rake changing smoothly with r/R)");
  }
  L.circulation_sign = along == 0 ? 1.0 : -1.0;
  // Core radius: the setting, but never more than a fifth of the distance from a control point
  // to the vortices of its own ring (the core must not blur the lattice itself).
  double dmin = 1e300;
  for (int k = 0; k < L.rings_per_blade(); ++k) {
    const auto& q = L.ring[static_cast<std::size_t>(k)];
    for (int e = 0; e < 6; ++e) {
      // The trailing-edge ring's control point lies on its trailing segments, which the wake's
      // first segments cancel: those pairs have no net vorticity and do not count.
      if ((e == 3 || e == 4) && k % L.M == L.M - 1) continue;
      const Eigen::Vector3d a = q[static_cast<std::size_t>(e)], d = q[static_cast<std::size_t>((e + 1) % 6)] - a;
      const double t = std::clamp((L.cp[static_cast<std::size_t>(k)] - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      const double dist = (a + t * d - L.cp[static_cast<std::size_t>(k)]).norm();
      if (dist > 1e-9 * L.D) dmin = std::min(dmin, dist);
    }
  }
  L.core = std::min(s.core * L.D, 0.2 * dmin);
  return L;
}

}  // namespace propwave::vlm
