#include "propwave/seakeeping/hull.hpp"

#include <algorithm>
#include <cmath>

#include "propwave/core/error.hpp"
#include "propwave/core/interp.hpp"

namespace propwave {

Hull scaled(const Hull& hull, double f) {
  Hull h = hull;
  h.lpp_m *= f;
  for (auto& st : h.stations) {
    st.x_m *= f;
    for (auto& p : st.points) p *= f;
  }
  return h;
}

double draft_at(const Hull& hull, double x, double draft_mid, double trim) {
  return draft_mid + trim * (0.5 - x / hull.lpp_m);
}

void check_waterline_below_hull_top(const Hull& hull, double T, double trim) {
  for (const auto& st : hull.stations) {
    if (st.points.empty()) continue;
    double top = st.points.front().y(), bottom = top;
    for (const auto& p : st.points) {
      top = std::max(top, p.y());
      bottom = std::min(bottom, p.y());
    }
    const double zwl = draft_at(hull, st.x_m, T, trim);
    if (zwl > top + 1e-9 * std::max(1.0, hull.lpp_m) && top > bottom)
      throw InputError(hull.source, "draft", std::to_string(T) + (trim != 0.0 ? " (trim " + std::to_string(trim) + ")" : ""),
                       "a waterline below the top of the hull: at the station x = " + std::to_string(st.x_m) +
                           " the waterline z = " + std::to_string(zwl) + " is above its highest offset, z = " +
                           std::to_string(top));
  }
}

SubmergedSection submerged_section(const HullStation& st, double zwl) {
  SubmergedSection s;
  s.x_m = st.x_m;
  // Clip the polyline at the first upward crossing of the waterline.
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < st.points.size(); ++i) {
    const Eigen::Vector2d p = st.points[i];
    if (p.y() <= zwl) {
      pts.push_back(p);
      continue;
    }
    if (i > 0 && st.points[i - 1].y() < zwl) {
      const Eigen::Vector2d a = st.points[i - 1];
      const double t = (zwl - a.y()) / (p.y() - a.y());
      pts.push_back(a + t * (p - a));
    }
    break;
  }
  double ymax = 0;
  for (const auto& p : pts) ymax = std::max(ymax, p.x());
  if (pts.size() < 2 || ymax <= 0) return s;
  const double eps = 1e-9 * std::max(1.0, ymax);
  // Split into lobes: runs with y > 0, each closed by its centre-plane contacts.
  std::vector<Eigen::Vector2d> cur;
  auto flush = [&](bool at_waterline) {
    if (cur.size() >= 2) {
      HalfContour c;
      for (const auto& p : cur) c.points.emplace_back(p.x(), p.y() - zwl);
      double half_area = 0, moment = 0;
      for (std::size_t k = 1; k < c.points.size(); ++k) {
        const auto& a = c.points[k - 1];
        const auto& b = c.points[k];
        const double dz = b.y() - a.y();
        half_area += 0.5 * (a.x() + b.x()) * dz;
        moment += dz * (a.x() * (2 * a.y() + b.y()) + b.x() * (a.y() + 2 * b.y())) / 6.0;
      }
      const double sign = half_area < 0 ? -1.0 : 1.0;
      if (std::abs(half_area) > 0) {
        s.area_m2 += 2.0 * std::abs(half_area);
        s.centroid_z_m += 2.0 * sign * moment;
        if (at_waterline) s.half_beam_wl_m = std::max(s.half_beam_wl_m, c.points.back().x());
        for (const auto& p : c.points) s.depth_m = std::max(s.depth_m, -p.y());
        s.lobes.push_back(std::move(c));
      }
    }
    cur.clear();
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool positive = pts[i].x() > eps;
    if (positive) {
      if (cur.empty()) cur.emplace_back(0.0, i > 0 ? pts[i - 1].y() : pts[i].y());
      cur.push_back(pts[i]);
    } else if (!cur.empty()) {
      cur.emplace_back(0.0, pts[i].y());
      flush(false);
    }
  }
  if (!cur.empty()) {
    const bool at_wl = std::abs(cur.back().y() - zwl) < 1e-12 * std::max(1.0, std::abs(zwl));
    flush(at_wl);
  }
  if (s.area_m2 > 0) s.centroid_z_m /= s.area_m2;
  return s;
}

Hydrostatics hydrostatics(const Hull& hull, double T, double trim) {
  if (hull.stations.size() < 2) throw InputError(hull.source, "stations", std::to_string(hull.stations.size()), "at least two stations");
  if (!(T > 0)) throw InputError(hull.source, "draft", std::to_string(T), "a positive draft");
  if (!std::isfinite(trim)) throw InputError(hull.source, "trim", std::to_string(trim), "a finite trim");
  check_waterline_below_hull_top(hull, T, trim);
  const std::size_t n = hull.stations.size();
  std::vector<double> x(n), A(n), Az(n), y(n), y3(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = hull.stations[i];
    const double zwl = draft_at(hull, st.x_m, T, trim);
    const SubmergedSection s = submerged_section(st, zwl);
    x[i] = st.x_m;
    A[i] = s.area_m2;
    Az[i] = s.area_m2 * (zwl + s.centroid_z_m);  // moment about the base line
    y[i] = s.half_beam_wl_m;
    y3[i] = y[i] * y[i] * y[i];
  }
  auto trap = [&](auto f) {
    double sum = 0;
    for (std::size_t i = 1; i < n; ++i) sum += 0.5 * (f(i) + f(i - 1)) * (x[i] - x[i - 1]);
    return sum;
  };
  Hydrostatics h;
  h.draft_m = T;
  h.trim_m = trim;
  h.volume_m3 = trap([&](std::size_t i) { return A[i]; });
  if (!(h.volume_m3 > 0)) throw InputError(hull.source, "draft", std::to_string(T), "a draft at which the hull displaces water");
  h.lcb_from_ap_m = trap([&](std::size_t i) { return x[i] * A[i]; }) / h.volume_m3;
  h.lcb_from_midship_pct = 100.0 * (h.lcb_from_ap_m - 0.5 * hull.lpp_m) / hull.lpp_m;
  h.kb_m = trap([&](std::size_t i) { return Az[i]; }) / h.volume_m3;
  h.waterplane_area_m2 = trap([&](std::size_t i) { return 2.0 * y[i]; });
  h.lcf_from_ap_m = trap([&](std::size_t i) { return 2.0 * x[i] * y[i]; }) / h.waterplane_area_m2;
  const double IT = trap([&](std::size_t i) { return 2.0 / 3.0 * y3[i]; });
  const double IL = trap([&](std::size_t i) {
    const double d = x[i] - h.lcf_from_ap_m;
    return 2.0 * y[i] * d * d;
  });
  h.bmt_m = IT / h.volume_m3;
  h.bml_m = IL / h.volume_m3;
  h.beam_wl_m = 2.0 * *std::max_element(y.begin(), y.end());
  const Interpolant1D area_curve(x, A, InterpMethod::linear);
  h.midship_area_m2 = area_curve(0.5 * hull.lpp_m);
  const double L = hull.lpp_m, B = h.beam_wl_m;
  h.cb = h.volume_m3 / (L * B * T);
  h.cm = h.midship_area_m2 / (B * T);
  h.cwp = h.waterplane_area_m2 / (L * B);
  h.cp = h.cb / h.cm;
  return h;
}

}  // namespace propwave
