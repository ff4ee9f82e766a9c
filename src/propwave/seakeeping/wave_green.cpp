#include "propwave/seakeeping/wave_green.hpp"

#include <Eigen/Geometry>
#include <math.h>  // j0, j1, y0, y1

#include <cmath>

#include "propwave/core/constants.hpp"
#include "propwave/core/error.hpp"
#include "propwave/core/quadrature.hpp"

namespace propwave::wave_green {
namespace {
using cd = std::complex<double>;

// Bessel functions of order 0 and 1: the C library's j0, j1, y0, y1 (POSIX; glibc's are the
// fdlibm rational approximations, accurate to a few ulp). std::cyl_bessel_j and
// std::cyl_neumann give the same values but by series and took half of a panel solve's time.
double bessel_j(int n, double x) { return n == 0 ? ::j0(x) : ::j1(x); }
double bessel_y(int n, double x) { return n == 0 ? ::y0(x) : ::y1(x); }

// The asymptotic series of H_n(x) - Y_n(x) for large x (A&S 12.1.31): from the integral
// (2 (x/2)^n / (sqrt(pi) Gamma(n + 1/2))) int_0^inf e^{-x t} (1 + t^2)^{n - 1/2} dt with
// the binomial series of (1 + t^2)^{n - 1/2}, summed while its terms decrease.
double struve_minus_neumann_asymptotic(int n, double x) {
  const double alpha = n - 0.5;
  double coef = 1.0;      // binom(alpha, m) (2m)!
  double sum = 1.0, last = 1.0;
  const double xi2 = 1.0 / (x * x);
  double xp = 1.0;
  for (int m = 1; m < 30; ++m) {
    coef *= (alpha - (m - 1)) / m * (2.0 * m - 1.0) * (2.0 * m);
    xp *= xi2;
    const double term = coef * xp;
    if (std::abs(term) >= std::abs(last)) break;
    sum += term;
    last = term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return n == 0 ? 2.0 / (pi * x) * sum : 2.0 / pi * sum;
}

struct Rule {
  QuadratureRule q = gauss_legendre(16);
};
const Rule& rule() {
  static const Rule r;
  return r;
}
}  // namespace

namespace {
// H_n(x) = sum_k (-1)^k (x/2)^{2k+n+1} / (Gamma(k + 3/2) Gamma(k + n + 3/2)) (A&S 12.1.3),
// n = 0, 1, for x <= 20; beyond it the asymptotic series of H_n - Y_n plus Y_n.
double struve(int n, double x) {
  if (x < 0) throw NumericalError("struve: negative argument");
  if (x > 20.0) return struve_minus_neumann_asymptotic(n, x) + bessel_y(n, x);
  // first terms: H0 2x/pi, H1 2x^2/(3 pi)
  double term = n == 0 ? 2.0 * x / pi : 2.0 * x * x / (3.0 * pi), sum = term;
  const double q = 0.25 * x * x;
  for (int k = 0; k < 200; ++k) {
    term *= -q / ((k + 1.5) * (k + n + 1.5));
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum) && k > 2) break;
  }
  return sum;
}
}  // namespace

double struve_h0(double x) { return struve(0, x); }
double struve_h1(double x) { return struve(1, x); }

Havelock havelock_pv(double h, double v) {
  if (!(h >= 0) || !(v <= 0) || (h == 0 && v == 0))
    throw NumericalError("havelock_pv: needs h >= 0, v <= 0, not both zero");
  const double a = -v, ea = std::exp(v);
  const double rho = std::hypot(h, v);
  Havelock r;
  if (h < 1e-12) {
    // On the vertical through the source: F = PV int e^{-a s} / (s - 1) ds = -e^{-a} Ei(a).
    r.F = -ea * std::expint(a);
    r.dF_dh = 0.0;
    r.dF_dv = r.F + 1.0 / rho;
    return r;
  }
  // The t-integrals over [0, a] (t = -tau) with e^{tau} expanded to second order done
  // analytically, the smooth remainders by Gauss-Legendre.
  //   I0 = int_0^a e^{tau - a} (h^2 + tau^2)^{-1/2} dtau
  //   I1 = int_0^a e^{tau - a} h (h^2 + tau^2)^{-3/2} dtau
  double I0 = 0, I1 = 0;
  if (a > 0) {
    const double s = std::hypot(h, a);
    const double ash = std::asinh(a / h);
    // int 1/s, tau/s, tau^2/(2 s) with s = sqrt(h^2 + tau^2)
    const double i0_0 = ash, i0_1 = s - h, i0_2 = 0.25 * (a * s - h * h * ash);
    // int h/s^3, h tau/s^3, h tau^2/(2 s^3)
    const double i1_0 = a / (h * s), i1_1 = 1.0 - h / s, i1_2 = 0.5 * h * (ash - a / s);
    double rem0 = 0, rem1 = 0;
    const auto& q = rule().q;
    for (std::size_t k = 0; k < q.nodes.size(); ++k) {
      const double tau = 0.5 * a * (q.nodes[k] + 1.0), w = 0.5 * a * q.weights[k];
      const double e = std::expm1(tau) - tau - 0.5 * tau * tau;  // e^tau - 1 - tau - tau^2/2
      const double st = std::sqrt(h * h + tau * tau);  // h > 1e-12 here: no underflow or overflow for hypot to guard
      rem0 += w * e / st;
      rem1 += w * e * h / (st * st * st);
    }
    I0 = ea * (i0_0 + i0_1 + i0_2 + rem0);
    I1 = ea * (i1_0 + i1_1 + i1_2 + rem1);
  }
  const double h0 = struve_h0(h), h1 = struve_h1(h);
  const double y0 = bessel_y(0, h), y1 = bessel_y(1, h);
  r.F = -0.5 * pi * ea * (h0 + y0) - I0;
  // H0' = 2/pi - H1, Y0' = -Y1
  r.dF_dh = -0.5 * pi * ea * (2.0 / pi - h1 - y1) + I1;
  r.dF_dv = r.F + 1.0 / rho;
  return r;
}

WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::hypot(dx, dy);
  const double h = K * R, v = K * (x.z() + xi.z());
  const Havelock f = havelock_pv(h, v);
  const double ev = std::exp(v), j0 = bessel_j(0, h), j1 = bessel_j(1, h);
  const cd I{0.0, 1.0};
  const cd W = 2.0 * f.F - 2.0 * pi * I * ev * j0;
  const cd Wh = 2.0 * f.dF_dh + 2.0 * pi * I * ev * j1;
  const cd Wv = 2.0 * f.dF_dv - 2.0 * pi * I * ev * j0;
  WavePart w;
  w.value = K * W;
  // dh/dxi = -K dx / R, dh/deta = -K dy / R, dv/dzeta = K
  const double cx = R > 0 ? dx / R : 0.0, cy = R > 0 ? dy / R : 0.0;
  w.grad_source = Eigen::Vector3cd(-K * K * Wh * cx, -K * K * Wh * cy, K * K * Wv);
  return w;
}

FlatPanel make_flat_panel(const std::vector<Eigen::Vector3d>& corners) {
  FlatPanel p;
  for (const auto& c : corners) {
    bool repeated = false;
    for (const auto& v : p.vertices) repeated = repeated || (c - v).norm() < 1e-12 * (1.0 + c.norm());
    if (!repeated) p.vertices.push_back(c);
  }
  if (p.vertices.size() >= 3 && (p.vertices.front() - p.vertices.back()).norm() < 1e-12) p.vertices.pop_back();
  if (p.vertices.size() < 3) return p;  // degenerate: area 0
  Eigen::Vector3d n;
  if (p.vertices.size() == 3) n = (p.vertices[1] - p.vertices[0]).cross(p.vertices[2] - p.vertices[0]);
  else n = (p.vertices[2] - p.vertices[0]).cross(p.vertices[3] - p.vertices[1]);
  const double nn = n.norm();
  if (!(nn > 0)) {
    p.vertices.clear();
    return p;
  }
  n /= nn;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : p.vertices) c += v;
  c /= static_cast<double>(p.vertices.size());
  for (auto& v : p.vertices) v -= n * n.dot(v - c);  // onto the mean plane
  // Area and area centroid by a fan from the first vertex.
  double area = 0;
  Eigen::Vector3d ac = Eigen::Vector3d::Zero();
  for (std::size_t k = 1; k + 1 < p.vertices.size(); ++k) {
    const double ta = 0.5 * (p.vertices[k] - p.vertices[0]).cross(p.vertices[k + 1] - p.vertices[0]).dot(n);
    area += ta;
    ac += ta * (p.vertices[0] + p.vertices[k] + p.vertices[k + 1]) / 3.0;
  }
  if (!(area > 0)) {
    p.vertices.clear();
    return p;
  }
  p.area = area;
  p.centroid = ac / area;
  p.normal = n;
  for (const auto& v : p.vertices) p.diameter = std::max(p.diameter, 2.0 * (v - p.centroid).norm());
  return p;
}

FlatPanel mirrored(const FlatPanel& p) {
  std::vector<Eigen::Vector3d> v(p.vertices.rbegin(), p.vertices.rend());
  for (auto& q : v) q.y() = -q.y();
  return make_flat_panel(v);
}

double solid_angle(const FlatPanel& p, const Eigen::Vector3d& x) {
  // Fan of triangles from the first vertex; van Oosterom & Strackee's formula, whose sign is
  // positive when the triangle turns clockwise seen from x, i.e. x on the side opposite its
  // normal; hence the minus.
  double omega = 0;
  const Eigen::Vector3d r1 = p.vertices[0] - x;
  const double l1 = r1.norm();
  for (std::size_t k = 1; k + 1 < p.vertices.size(); ++k) {
    const Eigen::Vector3d r2 = p.vertices[k] - x, r3 = p.vertices[k + 1] - x;
    const double l2 = r2.norm(), l3 = r3.norm();
    const double num = r1.dot(r2.cross(r3));
    const double den = l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1;
    omega -= 2.0 * std::atan2(num, den);
  }
  return omega;
}

double source_integral(const FlatPanel& p, const Eigen::Vector3d& x) {
  const std::size_t nv = p.vertices.size();
  double sum = 0;
  for (std::size_t k = 0; k < nv; ++k) {
    const Eigen::Vector3d& a = p.vertices[k];
    const Eigen::Vector3d& b = p.vertices[(k + 1) % nv];
    const Eigen::Vector3d e = b - a;
    const double l = e.norm();
    if (l < 1e-14) continue;
    const Eigen::Vector3d m = (e / l).cross(p.normal);  // the edge's outward normal in the plane
    const double s = (a - x).dot(m);                    // > 0 when x projects inside
    const double ra = (x - a).norm(), rb = (x - b).norm();
    const double den = ra + rb - l;
    if (den <= 1e-15 * l) continue;  // x on the edge itself: the term is s ln(...) with s = 0
    sum += s * std::log((ra + rb + l) / den);
  }
  const double z = (x - p.centroid).dot(p.normal);
  return sum - z * solid_angle(p, x);
}

RankineInfluence rankine_influence(const FlatPanel& p, const Eigen::Vector3d& x, bool self) {
  RankineInfluence out;
  const Eigen::Vector3d r = x - p.centroid;
  const double dist = r.norm();
  if (self) {
    out.source = source_integral(p, x);
  } else if (dist > 4.0 * p.diameter) {
    out.source = p.area / dist;
    out.dipole = p.area * r.dot(p.normal) / (dist * dist * dist);
  } else {
    out.source = source_integral(p, x);
    out.dipole = solid_angle(p, x);
  }
  return out;
}

}  // namespace propwave::wave_green
