#include "propwave/seakeeping/rankine.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/core/parallel.hpp"

namespace propwave {
namespace {
using cd = std::complex<double>;
using wave_green::FlatPanel;
constexpr cd I{0.0, 1.0};

// The waterline half breadth along the hull: the wetted stations make_panel_mesh joins.
struct Waterline {
  std::vector<double> x, y;
};
Waterline waterline(const StripModel& m) {
  Waterline w;
  for (std::size_t i = 0; i < m.sections.size(); ++i) {
    const SubmergedSection& s = m.sections[i];
    if (s.area_m2 <= 1e-9 * m.lpp_m * m.lpp_m || s.lobes.empty()) continue;
    w.x.push_back(m.x[i]);
    w.y.push_back(std::max(0.0, s.half_beam_wl_m));
  }
  if (w.x.size() < 2) throw InputError("rankine", "hull", "fewer than two wetted stations", "a hull with a wetted length");
  return w;
}

// The waterline half breadth at x, linear between the stations, 0 outside them.
double half_breadth(const Waterline& w, double x) {
  if (x <= w.x.front()) return x < w.x.front() ? 0.0 : w.y.front();
  if (x >= w.x.back()) return x > w.x.back() ? 0.0 : w.y.back();
  const auto it = std::upper_bound(w.x.begin(), w.x.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - w.x.begin());
  const double t = (x - w.x[i - 1]) / (w.x[i] - w.x[i - 1]);
  return w.y[i - 1] + t * (w.y[i] - w.y[i - 1]);
}

// Fornberg's (1988) weights of the derivatives 0..2 at z from the nodes x: c[m][j].
std::vector<std::array<double, 3>> fornberg(double z, const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::array<double, 3>> c(n, {0.0, 0.0, 0.0});
  double c1 = 1.0, c4 = x[0] - z;
  c[0][0] = 1.0;
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t mn = std::min<std::size_t>(i, 2);
    double c2 = 1.0;
    const double c5 = c4;
    c4 = x[i] - z;
    for (std::size_t j = 0; j < i; ++j) {
      const double c3 = x[i] - x[j];
      c2 *= c3;
      if (j == i - 1) {
        for (std::size_t k = mn; k >= 1; --k) c[i][k] = c1 * (double(k) * c[i - 1][k - 1] - c5 * c[i - 1][k]) / c2;
        c[i][0] = -c1 * c5 * c[i - 1][0] / c2;
      }
      for (std::size_t k = mn; k >= 1; --k) c[j][k] = (c4 * c[j][k] - double(k) * c[j][k - 1]) / c3;
      c[j][0] = c4 * c[j][0] / c3;
    }
    c1 = c2;
  }
  return c;
}

// The Rankine influence matrices of the panels and their images (images[0] the panels
// themselves) at the panels' own centroids: D = int d(1/r)/dn, S = int 1/r, summed over the
// images (a panel's own solid angle is 0, PV).
void rankine_matrices(const std::vector<const std::vector<FlatPanel>*>& images, Eigen::MatrixXd& D, Eigen::MatrixXd& S) {
  const std::vector<FlatPanel>& P = *images[0];
  const auto n = static_cast<Eigen::Index>(P.size());
  D.resize(n, n);
  S.resize(n, n);
  parallel_for(P.size(), [&](std::size_t r) {
    const auto i = static_cast<Eigen::Index>(r);
    for (Eigen::Index j = 0; j < n; ++j) {
      double d = 0, s = 0;
      for (std::size_t side = 0; side < images.size(); ++side) {
        const auto f = wave_green::rankine_influence((*images[side])[static_cast<std::size_t>(j)], P[r].centroid, side == 0 && j == i);
        s += f.source;
        d += f.dipole;
      }
      D(i, j) = d;
      S(i, j) = s;
    }
  }, 16);
}

// The potential-form integral equation (2 pi - D) phi = -S q for the normal velocity q.
Eigen::VectorXd rankine_potential(const Eigen::MatrixXd& D, const Eigen::MatrixXd& S, const Eigen::VectorXd& q) {
  Eigen::MatrixXd A = -D;
  A.diagonal().array() += two_pi;
  const Eigen::VectorXd phi = A.partialPivLu().solve(-S * q);
  if (!phi.allFinite()) throw NumericalError("rankine: non-finite steady potential");
  return phi;
}

// Geometric growth q of 'n' widths summing to 1 with the first 'first'; 1 if first >= 1/n.
double growth(int n, double first) {
  if (first * n >= 1.0) return 1.0;
  double lo = 1.0, hi = 2.0;
  while ((std::pow(hi, n) - 1) / (hi - 1) * first < 1.0) hi *= 2;
  for (int it = 0; it < 200; ++it) {
    const double q = 0.5 * (lo + hi);
    ((std::pow(q, n) - 1) / (q - 1) * first < 1.0 ? lo : hi) = q;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

FreeSurfaceGrid make_free_surface_grid(const StripModel& m, const RankineOptions& o, bool all_round) {
  const Waterline wl = waterline(m);
  const double L = m.lpp_m, dx = o.dx_L * L;
  if (!(dx > 0) || o.rows < 3 || !(o.side_L * L > 2 * m.beam_m) || o.upstream_L < 0 || !(o.downstream_L > 0))
    throw InputError("rankine", "free surface", "the grid's settings", "dx_L > 0, rows >= 3, side_L beyond the beam");
  FreeSurfaceGrid g;
  g.rows = o.rows;
  const double xs = wl.x.front(), xb = wl.x.back();
  const int n_down = std::max(1, static_cast<int>(std::lround(o.downstream_L * L / dx)));
  const int n_up = static_cast<int>(std::lround(o.upstream_L * L / dx));
  const int n_hull = std::max(2, static_cast<int>(std::lround((xb - xs) / dx)));
  for (int i = n_down; i > 0; --i) g.x_bounds.push_back(xs - i * dx);
  for (int i = 0; i <= n_hull; ++i) g.x_bounds.push_back(xs + (xb - xs) * i / n_hull);
  for (int i = 1; i <= n_up; ++i) g.x_bounds.push_back(xb + i * dx);
  g.columns = static_cast<int>(g.x_bounds.size()) - 1;
  const double Y = o.side_L * L;
  const double q = growth(o.rows, 0.5 * dx / Y);
  std::vector<double> s(static_cast<std::size_t>(o.rows) + 1, 0.0);
  for (int r = 1; r <= o.rows; ++r) s[static_cast<std::size_t>(r)] = q == 1.0 ? double(r) / o.rows : (std::pow(q, r) - 1) / (std::pow(q, o.rows) - 1);
  const double x_down = g.x_bounds.front(), x_up = g.x_bounds.back();
  for (int c = 0; c < g.columns; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    const double xa = g.x_bounds[cc], xc = g.x_bounds[cc + 1];
    const bool on_hull = xa >= xs - 1e-12 && xc <= xb + 1e-12;
    const double ya = on_hull ? half_breadth(wl, xa) : 0.0, yc = on_hull ? half_breadth(wl, xc) : 0.0;
    for (int r = 0; r < o.rows; ++r) {
      const double s0 = s[static_cast<std::size_t>(r)], s1 = s[static_cast<std::size_t>(r) + 1];
      auto yat = [&](double y_in, double t) { return y_in + (Y - y_in) * t; };
      std::vector<Eigen::Vector3d> corners = {{xa, yat(ya, s0), 0.0}, {xa, yat(ya, s1), 0.0}, {xc, yat(yc, s1), 0.0},
                                              {xc, yat(yc, s0), 0.0}};
      FlatPanel p = wave_green::make_flat_panel(corners);
      if (p.normal.z() > 0) {
        std::reverse(corners.begin(), corners.end());
        p = wave_green::make_flat_panel(corners);
      }
      g.panels.push_back(p);
      const double sm = 0.5 * (s0 + s1);
      g.row_slope.push_back((yat(yc, sm) - yat(ya, sm)) / (xc - xa));
      // The beach: nu grows as the square of the depth into the zone.
      const double cx = p.centroid.x(), cy = p.centroid.y();
      double b = 0;
      const double side0 = (1.0 - o.beach_fraction) * Y;
      if (cy > side0) b = std::max(b, std::pow((cy - side0) / (Y - side0), 2));
      const double down0 = xs - (1.0 - o.beach_fraction) * (xs - x_down);
      if (cx < down0) b = std::max(b, std::pow((down0 - cx) / (down0 - x_down), 2));
      if (all_round && o.upstream_L > 0) {
        const double up0 = xb + (1.0 - o.beach_fraction) * (x_up - xb);
        if (cx > up0) b = std::max(b, std::pow((cx - up0) / (x_up - up0), 2));
      }
      g.beach.push_back(std::min(1.0, b));
    }
  }
  return g;
}

HullGradient hull_gradient(const PanelMesh& hull, bool surface_images) {
  const auto& P = hull.panels;
  const std::size_t n = P.size();
  const auto N_ = static_cast<Eigen::Index>(n);
  HullGradient out;
  out.surface_images = surface_images;
  const int images = surface_images ? 4 : 2;
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t m = 0; m < 4; ++m) out.T[m][k].resize(N_, N_);
    out.c[k] = Eigen::VectorXd::Zero(N_);
  }
  // Slivers (under 1e-3 of the median area, where a station is barely wetted, as the KCS's
  // transom is by 0.6 mm at model scale) are neither fitted nor used in the fits of the double
  // body: their neighbours lie on a line and the fitted gradients there run to 1e10.
  std::vector<bool> sliver(n, false);
  if (surface_images && n > 0) {
    std::vector<double> a;
    for (const auto& p : P) a.push_back(p.area);
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n / 2), a.end());
    const double median = a[n / 2];
    for (std::size_t i = 0; i < n; ++i) sliver[i] = P[i].area < 1e-3 * median;
  }
  std::array<std::array<std::vector<Eigen::Triplet<double>>, 3>, 4> entries;
  constexpr std::size_t neighbours = 8;
  struct Candidate {
    double d2;
    std::size_t j;
    std::size_t image;
    Eigen::Vector3d d;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (sliver[i]) continue;
    const Eigen::Vector3d& c = P[i].centroid;
    const Eigen::Vector3d& ni = P[i].normal;
    // Candidates: the other panels and every panel's images, facing within 60 degrees of this one.
    std::vector<Candidate> cand;
    cand.reserve(static_cast<std::size_t>(images) * n);
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t m = 0; m < static_cast<std::size_t>(images); ++m) {
        if ((j == i && m == 0) || sliver[j]) continue;
        Eigen::Vector3d cj = P[j].centroid, nj = P[j].normal;
        if (m == 1 || m == 3) {
          cj.y() = -cj.y();
          nj.y() = -nj.y();
        }
        if (m >= 2) {
          cj.z() = -cj.z();
          nj.z() = -nj.z();
        }
        if (ni.dot(nj) < 0.5) continue;
        const Eigen::Vector3d d = cj - c;
        cand.push_back({d.squaredNorm(), j, m, d});
      }
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.d2 < b.d2; });
    // Tangent basis and the weighted least-squares fit f_j - f_i - q_i (d_j . n_i) = g . d_j
    // (the normal part of d_j taken out with the normal derivative q), weights 1/|d|^2, over
    // the nearest 'neighbours', more where they do not span both directions (a station's own
    // panels, close together, and the next station's further off).
    const Eigen::Vector3d t1 = ni.cross(std::abs(ni.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d t2 = ni.cross(t1);
    Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
    std::vector<Eigen::Vector2d> rows;
    std::vector<double> wts;
    std::size_t k = 0;
    bool spans = false;
    for (; k < cand.size() && !(k >= neighbours && spans); ++k) {
      const Eigen::Vector3d& d = cand[k].d;
      rows.emplace_back(d.dot(t1), d.dot(t2));
      wts.push_back(1.0 / cand[k].d2);
      N += wts.back() * rows.back() * rows.back().transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(N);
      spans = es.eigenvalues()(0) > 0.1 * es.eigenvalues()(1);
    }
    if (!spans) continue;  // no tangential gradient here
    const auto ii = static_cast<Eigen::Index>(i);
    const Eigen::Matrix2d Ninv = N.inverse();
    for (std::size_t a = 0; a < k; ++a) {
      const Eigen::Vector2d g = wts[a] * (Ninv * rows[a]);
      const auto jj = static_cast<Eigen::Index>(cand[a].j);
      for (std::size_t dir = 0; dir < 3; ++dir) {
        const double coef = g(0) * t1(static_cast<Eigen::Index>(dir)) + g(1) * t2(static_cast<Eigen::Index>(dir));
        entries[cand[a].image][dir].emplace_back(ii, jj, coef);
        entries[0][dir].emplace_back(ii, ii, -coef);
        out.c[dir](ii) -= coef * cand[a].d.dot(ni);
      }
    }
  }
  for (std::size_t m = 0; m < 4; ++m)
    for (std::size_t dir = 0; dir < 3; ++dir) out.T[m][dir].setFromTriplets(entries[m][dir].begin(), entries[m][dir].end());
  return out;
}

Eigen::VectorXd HullGradient::tangential(int k, const Eigen::VectorXd& f, int parity_y, int parity_z,
                                         const Eigen::VectorXd* q) const {
  const auto kk = static_cast<std::size_t>(k);
  Eigen::VectorXd g = T[0][kk] * f + static_cast<double>(parity_y) * (T[1][kk] * f);
  if (surface_images)
    g += static_cast<double>(parity_z) * (T[2][kk] * f) + static_cast<double>(parity_y * parity_z) * (T[3][kk] * f);
  if (q) g += c[kk].cwiseProduct(*q);
  return g;
}

HullXDerivative hull_x_derivative(const PanelMesh& hull) {
  const HullGradient g = hull_gradient(hull);
  HullXDerivative out;
  out.G = Eigen::MatrixXd(g.T[0][0] + g.T[1][0]);
  out.h = g.c[0];
  for (std::size_t i = 0; i < hull.panels.size(); ++i) out.h(static_cast<Eigen::Index>(i)) += hull.panels[i].normal.x();
  return out;
}

namespace {
// The panel's image in the calm surface (z -> -z), its corners reversed so that the normal is
// mirrored too.
FlatPanel mirrored_in_surface(const FlatPanel& p) {
  std::vector<Eigen::Vector3d> c(p.vertices.rbegin(), p.vertices.rend());
  for (auto& v : c) v.z() = -v.z();
  return wave_green::make_flat_panel(c);
}

// W . grad phi on the hull for a complex potential phi with normal derivative q (y-symmetric).
Eigen::VectorXcd stream_derivative(const HullGradient& G, const PanelMesh& hull, const Eigen::MatrixXd& W,
                                   const Eigen::VectorXcd& phi, const Eigen::VectorXcd& q) {
  const Eigen::VectorXd pr = phi.real(), pi_ = phi.imag(), qr = q.real(), qi = q.imag();
  Eigen::VectorXcd out = Eigen::VectorXcd::Zero(phi.size());
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd gr = G.tangential(k, pr, 1, 1, &qr), gi = G.tangential(k, pi_, 1, 1, &qi);
    for (Eigen::Index i = 0; i < phi.size(); ++i) {
      const double nk = hull.panels[static_cast<std::size_t>(i)].normal(k);
      out(i) += W(i, k) * cd(gr(i) + nk * qr(i), gi(i) + nk * qi(i));
    }
  }
  return out;
}
}  // namespace

DoubleBodyFlow double_body_flow(const PanelMesh& hull, const HullGradient& grad, double U, double zg, double rho) {
  const std::vector<FlatPanel>& P = hull.panels;
  const auto n = static_cast<Eigen::Index>(P.size());
  // Images: the centre plane (y), the calm surface (z) and both.
  std::array<std::vector<FlatPanel>, 4> img;
  for (const auto& p : P) {
    img[0].push_back(p);
    img[1].push_back(wave_green::mirrored(p));
    img[2].push_back(mirrored_in_surface(p));
    img[3].push_back(mirrored_in_surface(img[1].back()));
  }
  Eigen::MatrixXd D, S;
  rankine_matrices({&img[0], &img[1], &img[2], &img[3]}, D, S);
  // The disturbance of the stream -U x: d phi / dn = U n_x, so that W . n = 0.
  Eigen::VectorXd q(n), nx(n), ny(n), nz(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& nn = P[static_cast<std::size_t>(i)].normal;
    nx(i) = nn.x();
    ny(i) = nn.y();
    nz(i) = nn.z();
    q(i) = U * nn.x();
  }
  const Eigen::VectorXd phi = rankine_potential(D, S, q);
  DoubleBodyFlow f;
  f.velocity = Eigen::MatrixXd::Zero(n, 3);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd g = grad.tangential(k, phi, 1, 1, &q);
    for (Eigen::Index i = 0; i < n; ++i) f.velocity(i, k) = g(i) + P[static_cast<std::size_t>(i)].normal(k) * q(i);
  }
  f.velocity.col(0).array() -= U;
  // Surface gradients of the normal (S_ab = d_a n_b) and of W; n_y and W_y are odd in y, n_z
  // and W_z odd in z on the double body.
  if (!grad.surface_images) throw std::logic_error("double_body_flow: a gradient without the surface images");
  const std::array<int, 3> parity = {1, -1, 1}, parity_z = {1, 1, -1};
  const std::array<const Eigen::VectorXd*, 3> ncomp = {&nx, &ny, &nz};
  std::array<std::array<Eigen::VectorXd, 3>, 3> dn, dW;  // [b][a] = d_a (n_b), d_a (W_b)
  for (std::size_t b = 0; b < 3; ++b) {
    const Eigen::VectorXd Wb = f.velocity.col(static_cast<Eigen::Index>(b));
    for (std::size_t a = 0; a < 3; ++a) {
      dn[b][a] = grad.tangential(static_cast<int>(a), *ncomp[b], parity[b], parity_z[b]);
      dW[b][a] = grad.tangential(static_cast<int>(a), Wb, parity[b], parity_z[b]);
    }
  }
  f.normal_derivative = Eigen::MatrixXd::Zero(n, 3);
  f.m = Eigen::MatrixXd::Zero(n, 2);
  f.pressure = Eigen::VectorXd::Zero(n);
  f.pressure_gradient = Eigen::MatrixXd::Zero(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const FlatPanel& p = P[static_cast<std::size_t>(i)];
    const Eigen::Vector3d W = f.velocity.row(i).transpose();
    double div = 0;
    for (std::size_t b = 0; b < 3; ++b) div += dW[b][b](i);
    Eigen::Vector3d nW;  // (n . grad) W = -S W - (div_s W) n
    for (std::size_t a = 0; a < 3; ++a) {
      double sw = 0;
      for (std::size_t b = 0; b < 3; ++b) sw += dn[b][a](i) * W(static_cast<Eigen::Index>(b));
      nW(static_cast<Eigen::Index>(a)) = -sw - div * p.normal(static_cast<Eigen::Index>(a));
    }
    f.normal_derivative.row(i) = nW.transpose();
    const double x = p.centroid.x(), zp = p.centroid.z() - zg;
    f.m(i, 0) = -nW.z();
    f.m(i, 1) = -(p.normal.z() * W.x() - p.normal.x() * W.z() + zp * nW.x() - x * nW.z());
    f.pressure(i) = -0.5 * rho * (W.squaredNorm() - U * U);
    // grad p = -rho sum_b W_b grad W_b, grad W_b = grad_s W_b + n (n . grad) W_b.
    for (std::size_t a = 0; a < 3; ++a) {
      double s = 0;
      for (std::size_t b = 0; b < 3; ++b)
        s += W(static_cast<Eigen::Index>(b)) * (dW[b][a](i) + p.normal(static_cast<Eigen::Index>(a)) * nW(static_cast<Eigen::Index>(b)));
      f.pressure_gradient(i, static_cast<Eigen::Index>(a)) = -rho * s;
    }
  }
  return f;
}

RankineResult rankine_solve(const StripModel& m, const PanelMesh& hull, const FreeSurfaceGrid& fs,
                            const RankineOptions& o, double w, double U, double k, const Water& water) {
  const double g = water.gravity_mps2, rho = water.density_kgpm3;
  const double tau = U * w / g;
  if (U > 0 && tau < 0.25)
    throw InputError("rankine", "tau = U omega_e / g", std::to_string(tau),
                     "at least 0.25 (below it waves run ahead of the ship, which the upwind radiation condition excludes)");
  std::vector<FlatPanel> P = hull.panels;
  const Eigen::Index nh = static_cast<Eigen::Index>(P.size());
  P.insert(P.end(), fs.panels.begin(), fs.panels.end());
  const Eigen::Index n = static_cast<Eigen::Index>(P.size()), nf = n - nh;
  std::vector<FlatPanel> M;
  M.reserve(P.size());
  for (const auto& p : P) M.push_back(wave_green::mirrored(p));
  Eigen::MatrixXd D, S;
  rankine_matrices({&P, &M}, D, S);

  // The free-surface operator: dphi/dn = (1/g) (i omega + nu - U d/dx)^2 phi, d/dx along the
  // rows corrected for their slope by d/dy across them.
  const int R = fs.rows, C = fs.columns;
  auto idx = [R](int c, int r) { return static_cast<Eigen::Index>(c) * R + r; };
  // d/dy and d2/dy2 across three rows, centred where they can be, or upwind against a steady
  // W_y (from the side it comes from).
  auto y_stencils = [&](const Eigen::VectorXd* upwind) {
    std::array<Eigen::SparseMatrix<double>, 2> out{Eigen::SparseMatrix<double>(nf, nf), Eigen::SparseMatrix<double>(nf, nf)};
    std::vector<Eigen::Triplet<double>> ty, tyy;
    for (int c = 0; c < C; ++c)
      for (int r = 0; r < R; ++r) {
        const Eigen::Index i = idx(c, r);
        int r0 = std::clamp(r - 1, 0, R - 3);
        if (upwind) r0 = (*upwind)(i) > 0 ? std::clamp(r - 2, 0, R - 3) : std::clamp(r, 0, R - 3);
        std::vector<double> yn(3);
        for (int a = 0; a < 3; ++a) yn[static_cast<std::size_t>(a)] = fs.panels[static_cast<std::size_t>(idx(c, r0 + a))].centroid.y();
        const auto wy = fornberg(fs.panels[static_cast<std::size_t>(i)].centroid.y(), yn);
        for (int a = 0; a < 3; ++a) {
          ty.emplace_back(i, idx(c, r0 + a), wy[static_cast<std::size_t>(a)][1]);
          tyy.emplace_back(i, idx(c, r0 + a), wy[static_cast<std::size_t>(a)][2]);
        }
      }
    out[0].setFromTriplets(ty.begin(), ty.end());
    out[1].setFromTriplets(tyy.begin(), tyy.end());
    return out;
  };
  const auto [Dy0, Dyy0] = y_stencils(nullptr);
  std::vector<Eigen::Triplet<double>> tx, txx;
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) {
      const Eigen::Index i = idx(c, r);
      const double x0 = fs.panels[static_cast<std::size_t>(i)].centroid.x();
      // Upwind nodes: this panel and those ahead (+x), ghosts of zero potential past the edge.
      constexpr int nn = 4;
      std::vector<double> xn(static_cast<std::size_t>(nn));
      xn[0] = x0;
      for (int a = 1; a < nn; ++a)
        xn[static_cast<std::size_t>(a)] = c + a < C ? fs.panels[static_cast<std::size_t>(idx(c + a, r))].centroid.x()
                          : xn[static_cast<std::size_t>(a) - 1] + (fs.x_bounds[static_cast<std::size_t>(C)] - fs.x_bounds[static_cast<std::size_t>(C) - 1]);
      const auto wx = fornberg(x0, xn);
      for (int a = 0; a < nn; ++a)
        if (c + a < C) {
          tx.emplace_back(i, idx(c + a, r), wx[static_cast<std::size_t>(a)][1]);
          txx.emplace_back(i, idx(c + a, r), wx[static_cast<std::size_t>(a)][2]);
        }
    }
  // d/dx along the rows, corrected for their slope: - (dy/dx)_row d/dy.
  Eigen::SparseMatrix<double> Dx(nf, nf);
  Dx.setFromTriplets(tx.begin(), tx.end());
  const Eigen::VectorXd slope = Eigen::Map<const Eigen::VectorXd>(fs.row_slope.data(), nf);
  Dx -= slope.asDiagonal() * Dy0;
  Eigen::SparseMatrix<double> Dxx(nf, nf);
  Dxx.setFromTriplets(txx.begin(), txx.end());
  Eigen::VectorXcd lam(nf);
  for (Eigen::Index i = 0; i < nf; ++i) lam(i) = I * w + o.beach_strength * w * fs.beach[static_cast<std::size_t>(i)];
  // L = (1/g) [diag(lam^2) - 2 U diag(lam) Dx + U^2 Dxx], sparse (the nodes of one stencil).
  Eigen::SparseMatrix<cd> Lf(nf, nf);
  {
    std::vector<Eigen::Triplet<cd>> t;
    for (int col = 0; col < Dx.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(Dx, col); it; ++it)
        t.emplace_back(it.row(), it.col(), -2.0 * U / g * lam(it.row()) * it.value());
    for (int col = 0; col < Dxx.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(Dxx, col); it; ++it)
        t.emplace_back(it.row(), it.col(), cd(U * U / g * it.value()));
    for (Eigen::Index i = 0; i < nf; ++i) t.emplace_back(i, i, lam(i) * lam(i) / g);
    Lf.setFromTriplets(t.begin(), t.end());
  }
  // The double body's free surface (SteadyFlow::double_body_free_surface): its steady potential
  // from the same panels and integral equation with the calm surface as a rigid wall
  // (dphi/dn = U n_x on the hull, 0 on the free surface), differenced on the free-surface grid
  // as the unsteady potential is; then L - L_U, the double body's terms less the stream's, is
  // added to the operator, and the incident wave's share of them to the diffraction problem.
  const bool double_body_surface = o.steady_flow == RankineOptions::SteadyFlow::double_body_free_surface && U > 0;
  Eigen::VectorXd sWx = Eigen::VectorXd::Constant(nf, -U), sax = Eigen::VectorXd::Zero(nf), spzz = Eigen::VectorXd::Zero(nf);
  if (double_body_surface) {
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < nh; ++i) qd(i) = U * P[static_cast<std::size_t>(i)].normal.x();
    const Eigen::VectorXd phd = rankine_potential(D, S, qd).tail(nf);
    const Eigen::VectorXd px = Dx * phd, py = Dy0 * phd, pxx = Dxx * phd, pyy = Dyy0 * phd, pxy = Dy0 * (Dx * phd);
    // The unsteady potential's y-derivatives upwind against W_y (centred, they do not converge
    // with the panels: B35 5230 / 5415 / 1247 kg m/s at 0.025 / 0.0167 / 0.0125 Lpp).
    const auto [Dy, Dyy] = y_stencils(&py);
    const Eigen::SparseMatrix<double> Dxy = Dy * Dx;
    const Eigen::VectorXd Wx = px.array() - U, Wy = py;
    sWx = Wx;
    sax = Wx.cwiseProduct(pxx) + Wy.cwiseProduct(pxy);
    const Eigen::VectorXd say = Wx.cwiseProduct(pxy) + Wy.cwiseProduct(pyy);
    spzz = -(pxx + pyy);
    // (L - L_U) = (1/g) [-Phi_zz lam + (2 lam (W_x + U) + 2 a_x - Phi_zz W_x) Dx
    //   + (2 lam W_y + 2 a_y - Phi_zz W_y) Dy + (W_x^2 - U^2) Dxx + 2 W_x W_y Dxy + W_y^2 Dyy].
    const Eigen::ArrayXcd l = lam.array();
    const Eigen::VectorXcd c0 = (-spzz.array() * l / g).matrix();
    const Eigen::VectorXcd cx = ((2.0 * l * (Wx.array() + U) + 2.0 * sax.array() - spzz.array() * Wx.array()) / g).matrix();
    const Eigen::VectorXcd cy = ((2.0 * l * Wy.array() + 2.0 * say.array() - spzz.array() * Wy.array()) / g).matrix();
    const Eigen::VectorXd cxx = (Wx.array().square() - U * U) / g, cxy = 2.0 * Wx.array() * Wy.array() / g,
                          cyy = Wy.array().square() / g;
    Eigen::SparseMatrix<cd> Id(nf, nf);
    Id.setIdentity();
    Lf += c0.asDiagonal() * Id;
    Lf += cx.asDiagonal() * Dx.cast<cd>();
    Lf += cy.asDiagonal() * Dy.cast<cd>();
    Lf += (cxx.asDiagonal() * Dxx).cast<cd>();
    Lf += (cxy.asDiagonal() * Dxy).cast<cd>();
    Lf += (cyy.asDiagonal() * Dyy).cast<cd>();
  }
  Eigen::MatrixXcd A = (-D).cast<cd>();
  A.diagonal().array() += two_pi;
  A.rightCols(nf) += S.rightCols(nf).cast<cd>() * Lf;

  // The steady flow on the hull: its velocity W and the m-terms M_3, M_5 of the body condition
  // d phi_k / dn = i omega n_k + M_k (uniform stream: W = -U x, M_3 = 0, M_5 = U n_3).
  const Eigen::MatrixXd nj = mode_normals(hull, m.zg_m);
  const bool pressure = o.forces == RankineOptions::Forces::pressure;
  const bool double_body = o.steady_flow != RankineOptions::SteadyFlow::uniform && U > 0;
  const HullGradient grad = pressure ? hull_gradient(hull) : HullGradient{};
  Eigen::MatrixXd Wh = Eigen::MatrixXd::Zero(nh, 3), Mh(nh, 2);
  Wh.col(0).setConstant(-U);
  Mh.col(0).setZero();
  Mh.col(1) = U * nj.col(0);
  RankineResult res;
  if (double_body) {
    const DoubleBodyFlow db = double_body_flow(hull, hull_gradient(hull, true), U, m.zg_m, rho);
    Wh = db.velocity;
    Mh = db.m;
    // The steady pressure's restoring, both halves.
    for (Eigen::Index i = 0; i < (o.steady_restoring ? nh : 0); ++i) {
      const auto& p = P[static_cast<std::size_t>(i)];
      const double a2 = 2.0 * p.area;
      const Eigen::Vector3d gp = db.pressure_gradient.row(i).transpose();
      const Eigen::Vector3d xi5(p.centroid.z() - m.zg_m, 0.0, -p.centroid.x());  // e_y x r'
      const double d3 = gp.z(), d5 = gp.dot(xi5);
      res.restoring(0, 0) += d3 * nj(i, 0) * a2;
      res.restoring(0, 1) += (d5 * nj(i, 0) - db.pressure(i) * p.normal.x()) * a2;
      res.restoring(1, 0) += d3 * nj(i, 1) * a2;
      res.restoring(1, 1) += d5 * nj(i, 1) * a2;
    }
  }

  // Right-hand sides on the hull: unit heave and pitch velocity, the m-terms, and the diffraction.
  const bool diffraction = k > 0;
  Eigen::MatrixXcd qh(nh, diffraction ? 5 : 4);
  qh.leftCols(2) = nj.cast<cd>();
  qh.middleCols(2, 2) = Mh.cast<cd>();
  const double w0 = std::sqrt(g * k);
  // The incident wave phi_0 = (g / omega0) e^{kz + ikx} and its pressure on the hull,
  // -rho (i omega + W . grad) phi_0: -i rho g e^{kz + ikx} in the stream (omega - k U = omega0).
  Eigen::VectorXcd fk(nh);
  for (Eigen::Index i = 0; i < nh; ++i) {
    const auto& p = P[static_cast<std::size_t>(i)];
    const cd e = std::exp(k * p.centroid.z() + I * k * p.centroid.x());
    fk(i) = e;
    if (double_body && diffraction) fk(i) = e * (I * w + I * k * Wh(i, 0) + k * Wh(i, 2)) / (I * w0);
    if (diffraction) qh(i, 4) = -w0 * e * (p.normal.z() + I * p.normal.x());
  }
  Eigen::MatrixXcd rhs = -S.leftCols(nh).cast<cd>() * qh;
  // The double body's free surface: phi_0 satisfies the stream's condition, not this one, so the
  // diffraction potential's carries the difference, dphi_7/dn += (1/g) (L - L_U) phi_0 on z = 0:
  // [(2 lam (W_x + U) + 2 a_x - Phi_zz W_x) i k - (W_x^2 - U^2) k^2 - Phi_zz lam] phi_0 / g.
  if (double_body_surface && diffraction) {
    Eigen::VectorXcd forcing(nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      const cd phi0 = g / w0 * std::exp(I * k * fs.panels[static_cast<std::size_t>(i)].centroid.x());
      const double Wx = sWx(i);
      forcing(i) = ((2.0 * lam(i) * (Wx + U) + 2.0 * sax(i) - spzz(i) * Wx) * (I * k) - (Wx * Wx - U * U) * k * k - spzz(i) * lam(i)) *
                   phi0 / g;
    }
    rhs.col(4) -= S.rightCols(nf).cast<cd>() * forcing;
  }
  const Eigen::MatrixXcd sol = A.partialPivLu().solve(rhs);
  if (!sol.allFinite()) throw NumericalError("rankine: non-finite potentials at omega_e = " + std::to_string(w));

  // Per unit displacement: phi_k = i omega psi(n_k) + psi(M_k).
  const Eigen::VectorXcd phi3 = I * w * sol.col(0).head(nh) + sol.col(2).head(nh);
  const Eigen::VectorXcd phi5 = I * w * sol.col(1).head(nh) + sol.col(3).head(nh);
  // The force on mode j of a potential phi with normal derivative dphidn: Tuck's theorem,
  // rho int (i omega n_j - M_j) phi dS, or the pressure rho int (i omega phi + W . grad phi) n_j dS.
  auto force = [&](const Eigen::VectorXcd& phi, const Eigen::VectorXcd& dphidn, int j) {
    cd f = 0;
    if (pressure) {
      const Eigen::VectorXcd wgrad = stream_derivative(grad, hull, Wh, phi, dphidn);
      for (Eigen::Index i = 0; i < nh; ++i)
        f += rho * (I * w * phi(i) + wgrad(i)) * nj(i, j) * 2.0 * P[static_cast<std::size_t>(i)].area;
      return f;
    }
    for (Eigen::Index i = 0; i < nh; ++i)
      f += rho * (I * w * nj(i, j) - Mh(i, j)) * phi(i) * 2.0 * P[static_cast<std::size_t>(i)].area;
    return f;
  };
  const Eigen::VectorXcd q3 = I * w * nj.col(0).cast<cd>() + Mh.col(0).cast<cd>();
  const Eigen::VectorXcd q5 = I * w * nj.col(1).cast<cd>() + Mh.col(1).cast<cd>();
  for (int j = 0; j < 2; ++j)
    for (int kk = 0; kk < 2; ++kk) {
      const cd F = kk == 0 ? force(phi3, q3, j) : force(phi5, q5, j);  // = omega^2 A - i omega B
      res.coefficients.added_mass(j, kk) = F.real() / (w * w);
      res.coefficients.damping(j, kk) = -F.imag() / w;
    }
  res.excitation.setZero();
  if (diffraction) {
    const Eigen::VectorXcd phi7 = sol.col(4).head(nh);
    for (int j = 0; j < 2; ++j) {
      cd fkj = 0;
      for (Eigen::Index i = 0; i < nh; ++i) fkj += I * rho * g * fk(i) * nj(i, j) * 2.0 * P[static_cast<std::size_t>(i)].area;
      res.excitation(j) = fkj + force(phi7, qh.col(4), j);
    }
  }
  return res;
}

HeadSeaResponse head_sea_response_rankine(const StripModel& m, const PanelMesh& hull, const RankineOptions& o,
                                          double lol, double U, const Water& water) {
  const double g = water.gravity_mps2;
  HeadSeaResponse r = head_wave_response(lol, m.lpp_m, U, g, "rankine", panel_max_frequency(hull, g),
                                         "the highest this mesh resolves");
  const FreeSurfaceGrid fs = make_free_surface_grid(m, o, U == 0.0);
  const RankineResult s = rankine_solve(m, hull, fs, o, r.omega_e, U, r.wave_number, water);
  const Eigen::Vector2cd eta = solve_heave_pitch(m, water, 0.0, r.omega_e, s.coefficients.added_mass,
                                                 s.coefficients.damping, s.excitation, s.restoring);
  r.heave = eta(0);
  r.pitch = eta(1);
  if (!std::isfinite(std::abs(r.heave)) || !std::isfinite(std::abs(r.pitch)))
    throw NumericalError("rankine: non-finite motions at lambda/L = " + std::to_string(lol));
  r.rao = head_sea_rao(lol, r.heave, r.pitch, r.wave_number);
  r.sigma_aw = std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace propwave
