#include "propwave/propeller/vlm/unsteady.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/core/interp.hpp"
#include "propwave/propeller/vlm/biot_savart.hpp"
#include "propwave/propeller/vlm/steady_wake.hpp"

namespace propwave::vlm {
namespace {

struct WakeBlade {
  std::vector<std::vector<Eigen::Vector3d>> rows;  // row 0: the trailing edge now
  std::vector<std::vector<double>> gamma;          // interval k between rows k and k+1
  std::vector<int> span;                           // steps per interval
  // Interval k's trailing lines bend at mid[k]: the water that left the trailing edge half a
  // step after row k + 1's, convected since. Single-step intervals only (empty once merged):
  // a straight line between rows a step apart is a chord inside the helix, and next to the
  // trailing edge it lowered K_T by about 0.5 % at 6 degrees a step (docs/validation.md).
  std::vector<std::vector<Eigen::Vector3d>> mid;
};

// Vectors along each trailing line of the steady force-free wake, by age (linear, held beyond
// the ends): its induced velocities or its points (SteadyResult::free_wake_*).
class AlongTheLines {
 public:
  AlongTheLines(const std::vector<double>& age, const std::vector<std::vector<Eigen::Vector3d>>& values) {
    for (const auto& line : values) {
      std::array<Interpolant1D, 3> f;
      for (int c = 0; c < 3; ++c) {
        std::vector<double> y;
        for (const auto& v : line) y.push_back(v(c));
        f[static_cast<std::size_t>(c)] = Interpolant1D(age, y, InterpMethod::linear);
      }
      lines_.push_back(std::move(f));
    }
  }
  Eigen::Vector3d at(std::size_t line, double age) const {
    const auto& f = lines_[std::min(line, lines_.size() - 1)];
    const double a = std::clamp(age, f[0].x_min(), f[0].x_max());
    return {f[0](a), f[1](a), f[2](a)};
  }

 private:
  std::vector<std::array<Interpolant1D, 3>> lines_;
};

// A bound segment with its net-strength weights over the ring strengths.
struct BoundSegment {
  int blade, a_ring, b_ring;  // strength = Gamma[a_ring] - Gamma[b_ring] (b_ring < 0: none)
  Eigen::Vector3d p0, p1;     // blade frame
  int cp_ring;                // whose control point's wake velocity it uses
  bool leading;               // the strip's leading spanwise vortex (carries the leading-edge suction)
};

// One time-domain run: the lattice's fixed influences built once (the constructor), then the
// steps, each in five stages (run()).
class UnsteadyRun {
 public:
  UnsteadyRun(const Lattice& L, const VlmSettings& s, const SolverRequest& rq, const SteadyResult& steady);
  UnsteadyOutput run();

 private:
  void build_kutta_rings();
  void build_bound_segments();
  Eigen::Vector3d ring_velocity(int m, const Eigen::Vector3d& p) const;
  Eigen::Vector3d source_field(const Eigen::Vector3d& p, int blade) const;
  Eigen::Vector3d conv_velocity(const Eigen::Vector3d& p, double t) const;
  Eigen::Vector3d wake_velocity(const Eigen::Vector3d& p, double t, std::size_t line, double age, const Eigen::Vector3d& c,
                                const Eigen::Vector3d& a) const;
  void convect_and_shed(const PropellerState& st, const PropellerState& half, double t);
  void gather_wake(const PropellerState& st, bool far_now);
  Eigen::VectorXd right_hand_side(const PropellerState& st, double t, std::size_t step, bool far_now);
  void loads(const PropellerState& st, double t, std::size_t step, UnsteadyOutput& out);
  void coarsen();

  const Lattice& L_;
  const VlmSettings& s_;
  const SolverRequest& rq_;
  int NR_, NM_;
  double n_, omega_, rho_, nu_, dt_, VA_, delta_, u0_;
  std::size_t steps_;
  bool free_wake_, image_;
  AlongTheLines free_lines_, free_induced_;
  std::vector<std::array<Eigen::Vector3d, 7>> kutta_, kutta_image_;
  std::vector<std::array<Eigen::Vector3d, 6>> ring_image_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<BoundSegment> segs_;
  Eigen::Index NSb_ = 0;
  Eigen::MatrixXf Bx_, By_, Bz_;
  std::vector<Eigen::Vector3d> src_cp_, src_seg_;
  Eigen::Vector3d hub0_;
  // the state carried from step to step
  std::vector<WakeBlade> wake_;
  Eigen::VectorXd gamma_, gamma_prev_;
  SegmentSet ws_, wf_;  // the near and the far wake of the step
  std::vector<Eigen::Vector3d> v_far_, v_far_prev_;  // the far wake at the control points, blade frame: last refresh, the one before
  std::size_t far_step_ = 0, far_step_prev_ = 0;
  int far_refreshes_ = 0;
  std::size_t far_age_ = 16;  // start of the far wake, in steps of age
  std::vector<Eigen::Vector3d> cp_ship_, n_ship_, vw_;
};

UnsteadyRun::UnsteadyRun(const Lattice& L, const VlmSettings& s, const SolverRequest& rq, const SteadyResult& steady)
    : L_(L),
      s_(s),
      rq_(rq),
      NR_(L.rings()),
      NM_(L.rings_per_blade()),
      n_(rq.n_rps),
      omega_(two_pi * rq.n_rps),
      rho_(rq.water.density_kgpm3),
      nu_(rq.water.kinematic_viscosity_m2ps),
      dt_(rq.time.dt_s),
      VA_(rq.advance_speed_mps),
      delta_(L.core),
      u0_(s.wake_alignment == "inflow" ? 0.0 : steady.u0_mps),
      steps_(rq.time.steps()),
      free_wake_(s.wake_alignment == "force_free" && !steady.free_wake_induced.empty()),
      image_(s.hub == "image"),
      free_lines_(free_wake_ ? steady.free_wake_age : std::vector<double>{},
                  free_wake_ ? steady.free_wake_lines : std::vector<std::vector<Eigen::Vector3d>>{}),
      free_induced_(free_wake_ ? steady.free_wake_age : std::vector<double>{},
                    free_wake_ ? steady.free_wake_induced : std::vector<std::vector<Eigen::Vector3d>>{}),
      hub0_(rq.kinematics.spec().hub_position) {
  if (steps_ == 0) throw InputError("vlm", "time grid", "", "a positive time span and step");
  build_kutta_rings();
  // The hub image (VlmSettings::hub): every segment's image of opposite strength at the inverse
  // points in the hub cylinder, the bound rings' in the blade frame, the shed wake's about the
  // hub's axis of the step.
  if (image_) {
    for (const auto& q : L.ring) ring_image_.push_back(hub_inverse(q, L.r_hub));
    for (const auto& q : kutta_) kutta_image_.push_back(hub_inverse(q, L.r_hub));
  }
  // Influence matrix (blade frame, invariant under rigid motion).
  Eigen::MatrixXd A(NR_, NR_);
  for (int k = 0; k < NR_; ++k)
    for (int m = 0; m < NR_; ++m) A(k, m) = ring_velocity(m, L.cp[static_cast<std::size_t>(k)]).dot(L.normal[static_cast<std::size_t>(k)]);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(A);
  build_bound_segments();
  src_cp_.resize(static_cast<std::size_t>(NR_));
  src_seg_.resize(segs_.size());
  for (int k = 0; k < NR_; ++k) src_cp_[static_cast<std::size_t>(k)] = source_field(L.cp[static_cast<std::size_t>(k)], k / NM_);
  for (std::size_t i = 0; i < segs_.size(); ++i) src_seg_[i] = source_field(0.5 * (segs_[i].p0 + segs_[i].p1), segs_[i].blade);
  wake_.resize(static_cast<std::size_t>(L.Z));
  gamma_ = Eigen::VectorXd::Zero(NR_);
  gamma_prev_ = gamma_;
  v_far_.assign(static_cast<std::size_t>(NR_), Eigen::Vector3d::Zero());
  v_far_prev_ = v_far_;
  cp_ship_.resize(static_cast<std::size_t>(NR_));
  n_ship_.resize(static_cast<std::size_t>(NR_));
  vw_.resize(static_cast<std::size_t>(NR_));
  // Start of the far wake, in steps of age: inside the single-step rows (near_rows of them).
  far_age_ = static_cast<std::size_t>(std::max(1, std::min(16, std::max(2, s.near_rows))));
}

// Implicit Kutta ring behind each trailing-edge ring: from the trailing edge now to where it was
// one step ago under steady rotation and convection (blade frame), its trailing sides bent at the
// half step like the shed rows' (WakeBlade::mid). Its leading side bends at the strip's mid radius
// like the trailing-edge ring's trailing side, which it cancels; the shed rows behind it are
// straight between the node radii. With the force-free wake the ring's trailing sides lie on the
// steady mode's traced lines instead, where the shed rows go (a ring ending elsewhere than the row
// shed a step before leaves a spurious vortex pair at the trailing edge whose effect grows as the
// step shrinks).
void UnsteadyRun::build_kutta_rings() {
  const Lattice& L = L_;
  auto nominal_back = [&](const Eigen::Vector3d& p, double tau) {
    Eigen::Vector3d q = rotate_x(p, -L.spin_sign * omega_ * tau);
    q.x() -= (VA_ + u0_) * tau;
    return q;
  };
  auto traced_back = [&](int blade, int line, double tau) -> Eigen::Vector3d {
    return rotate_x(free_lines_.at(static_cast<std::size_t>(line), tau), blade_turn(L, blade));
  };
  const double dt = dt_;
  kutta_.resize(static_cast<std::size_t>(L.Z * L.N));
  for (int b = 0; b < L.Z; ++b)
    for (int j = 0; j < L.N; ++j) {
      const auto& te = L.te[static_cast<std::size_t>(b)];
      const Eigen::Vector3d a = te[static_cast<std::size_t>(j)], c = te[static_cast<std::size_t>(j) + 1];
      auto& q = kutta_[static_cast<std::size_t>(b * L.N + j)];
      if (free_wake_)
        q = {a, L.te_mid[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)], c, traced_back(b, j + 1, 0.5 * dt),
             traced_back(b, j + 1, dt), traced_back(b, j, dt), traced_back(b, j, 0.5 * dt)};
      else
        q = {a, L.te_mid[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)], c, nominal_back(c, 0.5 * dt), nominal_back(c, dt),
             nominal_back(a, dt), nominal_back(a, 0.5 * dt)};
    }
}

// Ring m with its hub image and, on a trailing-edge ring, its Kutta ring; unit strength.
Eigen::Vector3d UnsteadyRun::ring_velocity(int m, const Eigen::Vector3d& p) const {
  const auto mm = static_cast<std::size_t>(m);
  Eigen::Vector3d v = loop_velocity(L_.ring[mm], p, delta_);
  if (image_) v -= loop_velocity(ring_image_[mm], p, delta_);
  if (m % L_.M == L_.M - 1) {
    v += loop_velocity(kutta_[mm / static_cast<std::size_t>(L_.M)], p, delta_);
    if (image_) v -= loop_velocity(kutta_image_[mm / static_cast<std::size_t>(L_.M)], p, delta_);
  }
  return v;
}

// Bound segments (spanwise at each ring's leading edge, A -> Am -> B, and chordwise on each
// strip's outer side, B -> C), and their bound-induced velocity at the segment midpoints per unit
// ring strength (blade frame), for the key blade's segments only: the lattice turns into itself
// by a blade's angle, so blade b's segment i sees ring m of blade b' as the key blade's segment i
// sees ring m of blade b' - b (mod Z), turned by blade b's angle (PropellerGeometry: blade b at
// 2 pi b / Z about +x, mirrored for a left-hander). Single precision (velocities to about 1e-7
// relative): the matrices are streamed from memory at every step, so a Z-th of them and floats
// save time.
void UnsteadyRun::build_bound_segments() {
  const Lattice& L = L_;
  for (int b = 0; b < L.Z; ++b)
    for (int j = 0; j < L.N; ++j)
      for (int i = 0; i < L.M; ++i) {
        const int k = L.index(b, j, i);
        const auto& q = L.ring[static_cast<std::size_t>(k)];
        segs_.push_back({b, k, i > 0 ? k - 1 : -1, q[0], q[1], k, i == 0});
        segs_.push_back({b, k, i > 0 ? k - 1 : -1, q[1], q[2], k, i == 0});
        segs_.push_back({b, k, j + 1 < L.N ? k + L.M : -1, q[2], q[3], k, false});
      }
  const auto NS = static_cast<Eigen::Index>(segs_.size());
  NSb_ = NS / L.Z;
  Bx_.resize(NSb_, NR_);
  By_.resize(NSb_, NR_);
  Bz_.resize(NSb_, NR_);
  for (Eigen::Index i = 0; i < NSb_; ++i) {
    const Eigen::Vector3d mid = 0.5 * (segs_[static_cast<std::size_t>(i)].p0 + segs_[static_cast<std::size_t>(i)].p1);
    for (int m = 0; m < NR_; ++m) {
      const Eigen::Vector3d v = ring_velocity(m, mid);
      Bx_(i, m) = static_cast<float>(v.x());
      By_(i, m) = static_cast<float>(v.y());
      Bz_(i, m) = static_cast<float>(v.z());
    }
  }
}

// Other blades' thickness sources at the nominal section speeds (blade frame, constant).
Eigen::Vector3d UnsteadyRun::source_field(const Eigen::Vector3d& p, int blade) const {
  const std::size_t own = L_.src_pos.size() / static_cast<std::size_t>(L_.Z);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t q = 0; q < L_.src_pos.size(); ++q) {
    if (static_cast<int>(q / own) == blade) continue;
    const double r = L_.r_mid[static_cast<std::size_t>(L_.src_strip[q])];
    v += source_velocity(L_.src_pos[q], std::hypot(VA_, omega_ * r) * L_.src_q_per_speed[q], p, delta_);
  }
  return v;
}

// The frozen wakes' convection: the inflow plus the steady solution's mean axial induced velocity.
Eigen::Vector3d UnsteadyRun::conv_velocity(const Eigen::Vector3d& p, double t) const {
  Eigen::Vector3d v = rq_.inflow.convection_velocity(p, t);
  if (u0_ > 0) v.x() -= wake_induced_axial(u0_, hub0_.x() - p.x(), L_.R);
  return v;
}

// wake_alignment "force_free": the shed wake's nodes move with the inflow plus the steady
// force-free wake's induced velocity on their trailing line at their age (SteadyResult), taken
// about the shaft's axis of the moment (hub c, axis a), so that without motion they follow the
// steady mode's traced lines.
Eigen::Vector3d UnsteadyRun::wake_velocity(const Eigen::Vector3d& p, double t, std::size_t line, double age, const Eigen::Vector3d& c,
                                           const Eigen::Vector3d& a) const {
  if (!free_wake_) return conv_velocity(p, t);
  const Eigen::Vector3d c_u = free_induced_.at(line, age);
  const Eigen::Vector3d d = p - c, radial = d - d.dot(a) * a;
  const double r = radial.norm();
  const Eigen::Vector3d er = r > 1e-12 ? Eigen::Vector3d(radial / r) : Eigen::Vector3d::Zero();
  return rq_.inflow.convection_velocity(p, t) + c_u.x() * a + c_u.y() * er + c_u.z() * a.cross(er);
}

// 1. Convect the wake by one step and shed a new row at the trailing edges, with the midpoints
//    of the interval it opens (the trailing edge half a step ago, convected).
void UnsteadyRun::convect_and_shed(const PropellerState& st, const PropellerState& half, double t) {
  const double dt = dt_;
  const Eigen::Vector3d axis_half = half.blade_to_ship * Eigen::Vector3d::UnitX();
  for (int b = 0; b < L_.Z; ++b) {
    auto& w = wake_[static_cast<std::size_t>(b)];
    // Row k is sum(span[0..k-1]) steps old at t - dt, an interval's bend half a step older.
    double age = 0;
    for (std::size_t k = 0; k < w.rows.size(); ++k) {
      for (std::size_t j = 0; j < w.rows[k].size(); ++j)
        w.rows[k][j] += wake_velocity(w.rows[k][j], t - dt, j, age + 0.5 * dt, half.hub, axis_half) * dt;
      if (k < w.mid.size())
        for (std::size_t j = 0; j < w.mid[k].size(); ++j)
          w.mid[k][j] += wake_velocity(w.mid[k][j], t - dt, j, age + dt, half.hub, axis_half) * dt;
      if (k < w.span.size()) age += w.span[k] * dt;
    }
    std::vector<Eigen::Vector3d> te, mid;
    for (std::size_t j = 0; j < L_.te[static_cast<std::size_t>(b)].size(); ++j) {
      const Eigen::Vector3d& p = L_.te[static_cast<std::size_t>(b)][j];
      te.push_back(st.position_of(p));
      const Eigen::Vector3d q = half.position_of(p);
      mid.push_back(q + wake_velocity(q, t - 0.5 * dt, j, 0.25 * dt, half.hub, axis_half) * (0.5 * dt));
    }
    if (w.rows.empty()) {
      w.rows.push_back(std::move(te));
    } else {
      w.rows.insert(w.rows.begin(), std::move(te));
      w.gamma.insert(w.gamma.begin(), std::vector<double>(static_cast<std::size_t>(L_.N), 0.0));  // ring 0: set after the solve
      w.span.insert(w.span.begin(), 1);
      w.mid.insert(w.mid.begin(), std::move(mid));
    }
  }
}

// 2a. The shed wake's segments, near (younger than far_age steps) and, at a refresh, far.
void UnsteadyRun::gather_wake(const PropellerState& st, bool far_now) {
  const Lattice& L = L_;
  const Eigen::Matrix3d& Rb = st.blade_to_ship;
  ws_.clear();
  wf_.clear();
  // A shed segment and, with the hub image, its image about the hub's axis now.
  auto ship_inverse = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return st.position_of(hub_inverse(Rb.transpose() * (p - st.hub), L.r_hub));
  };
  auto add = [&](SegmentSet& set, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double g) {
    set.add(a, b, g);
    if (image_) set.add(ship_inverse(a), ship_inverse(b), -g);
  };
  for (int b = 0; b < L.Z; ++b) {
    const auto& w = wake_[static_cast<std::size_t>(b)];
    const std::size_t K = w.gamma.size();  // intervals
    std::vector<char> far(K, 0);
    for (std::size_t k = 0, age = 0; k < K; age += static_cast<std::size_t>(w.span[k]), ++k) far[k] = age >= far_age_ ? 1 : 0;
    for (std::size_t k = 1; k <= K; ++k) {
      const auto& row = w.rows[k];
      SegmentSet& set = far[k - 1] ? wf_ : ws_;  // the younger interval's age decides near or far
      if (&set == &wf_ && !far_now) continue;
      for (int j = 0; j < L.N; ++j) {
        const double g = (k < K ? w.gamma[k][static_cast<std::size_t>(j)] : 0.0) - (k >= 2 ? w.gamma[k - 1][static_cast<std::size_t>(j)] : 0.0);
        if (g != 0.0) add(set, row[static_cast<std::size_t>(j)], row[static_cast<std::size_t>(j) + 1], g);
      }
      if (k < K) {
        const auto& next = w.rows[k + 1];
        SegmentSet& tset = far[k] ? wf_ : ws_;
        if (&tset == &wf_ && !far_now) continue;
        const auto& bend = w.mid[k];
        for (int j = 0; j <= L.N; ++j) {
          const double g = (j > 0 ? w.gamma[k][static_cast<std::size_t>(j) - 1] : 0.0) - (j < L.N ? w.gamma[k][static_cast<std::size_t>(j)] : 0.0);
          if (g == 0.0) continue;
          const auto jj = static_cast<std::size_t>(j);
          if (bend.empty()) {
            add(tset, row[jj], next[jj], g);
          } else {
            add(tset, row[jj], bend[jj], g);
            add(tset, bend[jj], next[jj], g);
          }
        }
      }
    }
  }
}

// 2b. Wake-induced velocities at the control points (rings k >= 1; ring 0 is in A) and the
//     normal-velocity condition. The far wake, intervals that start far_age steps or more behind
//     the trailing edge, is re-evaluated every far_update_every steps and carried in the blade
//     frame in between: it turns with the blades (in open water it is steady in the blade frame),
//     so the carried velocity stands for the far wake of now, and the live sum takes exactly the
//     wake younger than far_age. far_age lies among the single-step rows, so no interval
//     straddles the boundary. (A boundary set by the rows' merge level moved by up to 4 steps
//     between refreshes and made a +-6 % sawtooth in the thrust.) In a stream that is not
//     axisymmetric (crossflow, a wake field) the far wake changes in the blade frame as the blade
//     turns: between refreshes the velocity is extrapolated linearly from the last two (held, the
//     key blade's once-per-revolution thrust in a crossflow of 0.2 nD was 26 % high at 4 steps;
//     extrapolated from refreshes 2 steps apart it is within 0.5 % of the every-step value;
//     docs/validation.md, "The far wake in a stream that is not axisymmetric").
Eigen::VectorXd UnsteadyRun::right_hand_side(const PropellerState& st, double t, std::size_t step, bool far_now) {
  const Eigen::Matrix3d& Rb = st.blade_to_ship;
  if (far_now) {
    far_step_prev_ = far_step_;
    far_step_ = step;
    ++far_refreshes_;
  }
  Eigen::VectorXd rhs(NR_);
  for (int k = 0; k < NR_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    cp_ship_[kk] = st.position_of(L_.cp[kk]);
    n_ship_[kk] = Rb * L_.normal[kk];
    if (far_now) {
      v_far_prev_[kk] = v_far_[kk];
      v_far_[kk] = wf_.size() ? Eigen::Vector3d(Rb.transpose() * induced_velocity(wf_, cp_ship_[kk], delta_))
                              : Eigen::Vector3d::Zero();  // blade frame
    }
    Eigen::Vector3d vf = v_far_[kk];
    if (!far_now && far_refreshes_ >= 2)
      vf += static_cast<double>(step - far_step_) / static_cast<double>(far_step_ - far_step_prev_) * (vf - v_far_prev_[kk]);
    vw_[kk] = induced_velocity(ws_, cp_ship_[kk], delta_) + Rb * vf;
    const Eigen::Vector3d v = rq_.inflow.velocity(cp_ship_[kk], t) - st.velocity_at(cp_ship_[kk]) + vw_[kk] + Rb * src_cp_[kk];
    rhs(k) = -v.dot(n_ship_[kk]);
  }
  return rhs;
}

// 4. Forces: Kutta-Joukowski on the bound segments with the local velocity (the unrealised part
//    of the leading-edge suction taken off), the unsteady term, the section drag; recorded in the
//    shaft frame with every blade's thrust.
void UnsteadyRun::loads(const PropellerState& st, double t, std::size_t step, UnsteadyOutput& out) {
  const Lattice& L = L_;
  const Eigen::Matrix3d& Rb = st.blade_to_ship;
  const double rho = rho_;
  Eigen::VectorXf gperm(NR_), ux(NSb_), uy(NSb_), uz(NSb_);  // circulations as blade b sees them
  std::vector<Eigen::Vector3d> vbound(segs_.size());
  const Eigen::VectorXf gf = gamma_.cast<float>();
  for (int b = 0; b < L.Z; ++b) {
    for (int d = 0; d < L.Z; ++d) gperm.segment(d * NM_, NM_) = gf.segment(((d + b) % L.Z) * NM_, NM_);
    ux.noalias() = Bx_ * gperm;
    uy.noalias() = By_ * gperm;
    uz.noalias() = Bz_ * gperm;
    const double ang = L.spin_sign * two_pi * b / L.Z;
    for (Eigen::Index i = 0; i < NSb_; ++i) vbound[static_cast<std::size_t>(b * NSb_ + i)] = rotate_x(Eigen::Vector3d(ux(i), uy(i), uz(i)), ang);
  }
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  std::vector<double> blade_T(static_cast<std::size_t>(L.Z), 0.0);
  const Eigen::Vector3d axis = st.shaft_axis();
  for (std::size_t i = 0; i < segs_.size(); ++i) {
    const BoundSegment& sg = segs_[i];
    const double g = gamma_(sg.a_ring) - (sg.b_ring >= 0 ? gamma_(sg.b_ring) : 0.0);
    if (g == 0.0) continue;
    const Eigen::Vector3d p0 = st.position_of(sg.p0), p1 = st.position_of(sg.p1), mid = 0.5 * (p0 + p1);
    const Eigen::Vector3d v = rq_.inflow.velocity(mid, t) - st.velocity_at(mid) + vw_[static_cast<std::size_t>(sg.cp_ring)] +
                              Rb * (vbound[i] + src_seg_[i]);
    Eigen::Vector3d f = rho * g * v.cross(p1 - p0);
    if (sg.leading && s_.leading_edge_suction < 1.0)  // the unrealised part of the suction
      f += (1.0 - s_.leading_edge_suction) * leading_edge_suction_force(L, (sg.a_ring % NM_) / L.M, g, rho, (p1 - p0).norm()) *
           (Rb * L.chordwise[static_cast<std::size_t>(sg.a_ring)]);
    F += f;
    M += (mid - st.hub).cross(f);
    blade_T[static_cast<std::size_t>(sg.blade)] += f.dot(axis);
  }
  for (int k = 0; k < NR_; ++k) {  // unsteady term
    // rho dGamma/dt across the sheet, along the suction-side normal for the blade's circulation
    const double dG = step > 0 ? L.circulation_sign * (gamma_(k) - gamma_prev_(k)) / dt_ : 0.0;
    const Eigen::Vector3d f = rho * dG * L.area[static_cast<std::size_t>(k)] * n_ship_[static_cast<std::size_t>(k)];
    F += f;
    M += (cp_ship_[static_cast<std::size_t>(k)] - st.hub).cross(f);
    blade_T[static_cast<std::size_t>(k / NM_)] += f.dot(axis);
  }
  if (s_.viscous)
    for (int b = 0; b < L.Z; ++b)
      for (int j = 0; j < L.N; ++j) {
        const int k = L.index(b, j, L.M / 2);
        const Eigen::Vector3d& p = cp_ship_[static_cast<std::size_t>(k)];
        const Eigen::Vector3d v = rq_.inflow.velocity(p, t) - st.velocity_at(p) + vw_[static_cast<std::size_t>(k)];
        const double Vm = v.norm(), c = L.chord[static_cast<std::size_t>(j)];
        const double cd = section_drag_coefficient(Vm * c / nu_, L.t_c[static_cast<std::size_t>(j)]);
        const Eigen::Vector3d f = 0.5 * rho * Vm * cd * c * L.dr[static_cast<std::size_t>(j)] * v;
        F += f;
        M += (p - st.hub).cross(f);
        blade_T[static_cast<std::size_t>(b)] += f.dot(axis);
      }
  if (!F.allFinite() || !M.allFinite()) throw NumericalError("vlm: non-finite forces at t = " + std::to_string(t));
  const Eigen::Matrix3d to_shaft = st.shaft_to_ship.transpose();
  auto& h = out.result.history;
  h.t.push_back(t);
  h.force.push_back(to_shaft * F);
  h.moment.push_back(to_shaft * M);
  for (int b = 0; b < L.Z; ++b) out.blade_thrust[static_cast<std::size_t>(b)].push_back(blade_T[static_cast<std::size_t>(b)]);
}

// 5. Coarsen: keep near_rows single-step intervals, then rows_per_level of each doubled span;
//    drop the wake older than wake_revolutions.
void UnsteadyRun::coarsen() {
  const int max_level_rows = std::max(2, s_.rows_per_level);
  const double max_age = s_.wake_revolutions / (n_ * dt_);  // steps
  for (auto& w : wake_) {
    // Spans are non-decreasing powers of two from the youngest interval to the oldest.
    std::size_t start = 0;
    for (int span = 1; start < w.span.size() && span <= (1 << 20); span *= 2) {
      std::size_t end = start;
      while (end < w.span.size() && w.span[end] == span) ++end;
      const int limit = span == 1 ? std::max(2, s_.near_rows) : max_level_rows;
      if (static_cast<int>(end - start) > limit) {
        // Merge the two oldest intervals of this span: drop the row between them; the shed
        // vorticity there moves to the merged ring's ends.
        const std::size_t a = end - 2, b = end - 1;
        for (int j = 0; j < L_.N; ++j)
          w.gamma[a][static_cast<std::size_t>(j)] = 0.5 * (w.gamma[a][static_cast<std::size_t>(j)] + w.gamma[b][static_cast<std::size_t>(j)]);
        w.span[a] = 2 * span;
        w.rows.erase(w.rows.begin() + static_cast<std::ptrdiff_t>(b));
        w.gamma.erase(w.gamma.begin() + static_cast<std::ptrdiff_t>(b));
        w.span.erase(w.span.begin() + static_cast<std::ptrdiff_t>(b));
        w.mid[a].clear();  // a merged ring is a straight chord again
        w.mid.erase(w.mid.begin() + static_cast<std::ptrdiff_t>(b));
        end = a;
      }
      start = end;
    }
    double age = 0;
    for (int sp : w.span) age += sp;
    while (!w.span.empty() && age > max_age) {
      age -= w.span.back();
      w.span.pop_back();
      w.gamma.pop_back();
      w.rows.pop_back();
      w.mid.pop_back();
    }
  }
}

UnsteadyOutput UnsteadyRun::run() {
  const Lattice& L = L_;
  UnsteadyOutput out;
  out.blade_thrust.assign(static_cast<std::size_t>(L.Z), {});
  out.strip_radius = L.r_mid;
  std::vector<double> circ_sum(static_cast<std::size_t>(L.N), 0.0);
  int circ_count = 0;
  const std::size_t steps_per_rev = static_cast<std::size_t>(std::max(1.0, std::round(1.0 / (n_ * dt_))));
  for (std::size_t step = 0; step <= steps_; ++step) {
    // Uniform steps, the last one at or just after t_end (a shorter last step sheds a short
    // wake ring and spikes the unsteady term; the analysis window cuts at t_end).
    const double t = static_cast<double>(step) * dt_;
    const PropellerState st = rq_.kinematics.at(t);
    convect_and_shed(st, rq_.kinematics.at(t - 0.5 * dt_), t);
    const bool far_now = step % static_cast<std::size_t>(std::max(1, s_.far_update_every)) == 0;
    gather_wake(st, far_now);
    const Eigen::VectorXd rhs = right_hand_side(st, t, step, far_now);
    // 3. Solve; the newest wake ring takes the trailing-edge strength.
    gamma_prev_ = gamma_;
    gamma_ = lu_.solve(rhs);
    for (int b = 0; b < L.Z; ++b) {
      auto& w = wake_[static_cast<std::size_t>(b)];
      if (!w.gamma.empty())
        for (int j = 0; j < L.N; ++j) w.gamma[0][static_cast<std::size_t>(j)] = gamma_(L.index(b, j, L.M - 1));
    }
    loads(st, t, step, out);
    if (step + steps_per_rev > steps_) {
      for (int j = 0; j < L.N; ++j) circ_sum[static_cast<std::size_t>(j)] += L.circulation_sign * gamma_(L.index(0, j, L.M - 1));
      ++circ_count;
    }
    coarsen();
  }
  for (int j = 0; j < L.N; ++j) out.strip_circulation_mean.push_back(circ_count ? circ_sum[static_cast<std::size_t>(j)] / circ_count : 0.0);
  out.result.diagnostics["rings"] = NR_;
  out.result.diagnostics["steps"] = static_cast<double>(steps_);
  out.result.diagnostics["core_radius_m"] = delta_;
  out.result.diagnostics["wake_u0_mps"] = u0_;
  std::size_t rows = 0;
  for (const auto& w : wake_) rows += w.rows.size();
  out.result.diagnostics["wake_rows_per_blade"] = static_cast<double>(rows) / L.Z;
  return out;
}

}  // namespace

UnsteadyOutput run_unsteady(const Lattice& L, const VlmSettings& s, const SolverRequest& rq,
                            const SteadyResult& steady) {
  return UnsteadyRun(L, s, rq, steady).run();
}

}  // namespace propwave::vlm
