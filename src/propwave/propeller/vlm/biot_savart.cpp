#include "propwave/propeller/vlm/biot_savart.hpp"

#include <cmath>

#include "propwave/core/constants.hpp"

namespace propwave::vlm {

void SegmentSet::clear() {
  ax.clear(); ay.clear(); az.clear(); bx.clear(); by.clear(); bz.clear(); gamma.clear();
}

void SegmentSet::reserve(std::size_t n) {
  for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &gamma}) v->reserve(n);
}

void SegmentSet::add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double g) {
  ax.push_back(a.x()); ay.push_back(a.y()); az.push_back(a.z());
  bx.push_back(b.x()); by.push_back(b.y()); bz.push_back(b.z());
  gamma.push_back(g);
}

Eigen::Vector3d induced_velocity(const SegmentSet& s, const Eigen::Vector3d& p, double delta) {
  const double px = p.x(), py = p.y(), pz = p.z(), d2 = delta * delta;
  const std::size_t n = s.size();
  const double* ax = s.ax.data(); const double* ay = s.ay.data(); const double* az = s.az.data();
  const double* bx = s.bx.data(); const double* by = s.by.data(); const double* bz = s.bz.data();
  const double* g = s.gamma.data();
  double vx = 0, vy = 0, vz = 0;
#pragma omp simd reduction(+ : vx, vy, vz)
  for (std::size_t i = 0; i < n; ++i) {
    const double r1x = px - ax[i], r1y = py - ay[i], r1z = pz - az[i];
    const double r2x = px - bx[i], r2y = py - by[i], r2z = pz - bz[i];
    const double r0x = bx[i] - ax[i], r0y = by[i] - ay[i], r0z = bz[i] - az[i];
    const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
    const double c2 = cx * cx + cy * cy + cz * cz + d2 * (r0x * r0x + r0y * r0y + r0z * r0z) + 1e-300;
    const double n1 = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z + 1e-300);
    const double n2 = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z + 1e-300);
    const double k = g[i] * ((r0x * r1x + r0y * r1y + r0z * r1z) / n1 - (r0x * r2x + r0y * r2y + r0z * r2z) / n2) / c2;
    vx += k * cx;
    vy += k * cy;
    vz += k * cz;
  }
  return Eigen::Vector3d(vx, vy, vz) / (4.0 * pi);
}

Eigen::Vector3d segment_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& p, double delta) {
  const Eigen::Vector3d r1 = p - a, r2 = p - b, r0 = b - a;
  const Eigen::Vector3d c = r1.cross(r2);
  const double c2 = c.squaredNorm() + delta * delta * r0.squaredNorm() + 1e-300;
  const double k = r0.dot(r1 / (r1.norm() + 1e-300) - r2 / (r2.norm() + 1e-300)) / c2;
  return c * (k / (4.0 * pi));
}

Eigen::Vector3d source_velocity(const Eigen::Vector3d& c, double q, const Eigen::Vector3d& p, double delta) {
  const Eigen::Vector3d r = p - c;
  const double d = r.squaredNorm() + delta * delta;
  return r * (q / (4.0 * pi * d * std::sqrt(d)));
}

}  // namespace propwave::vlm
