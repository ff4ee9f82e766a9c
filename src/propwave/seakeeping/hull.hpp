#pragma once
// Hull geometry as stations of half sections, and what follows from it: submerged sections
// at any draft and trim, and hydrostatics.
//
// Hull frame: x from the aft perpendicular (AP, x = 0) to the forward perpendicular (FP,
// x = Lpp), z above the base line (keel at midship), y half-breadth from the centre plane.
// Each station is an ordered polyline of (y, z) from the keel upwards, as in the NMRI offset
// files; it may touch the centre plane more than once (a bulb, a rudder, a skeg): the parts
// with y > 0 between centre-plane contacts are its lobes.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "propwave/seakeeping/section_hydro.hpp"

namespace propwave {

struct HullStation {
  double x_m = 0;
  std::vector<Eigen::Vector2d> points;  // (y, z), keel first
};

struct Hull {
  std::string name;
  std::string source;  // where it was read from
  double lpp_m = 0;
  std::vector<HullStation> stations;  // increasing x
};

// Every length multiplied by 'factor' (model -> full scale: the scale ratio; full -> model: 1/ratio).
Hull scaled(const Hull& hull, double factor);

// The part of a station below a waterline, in section coordinates (y, z) with z = 0 on the
// waterline (negative below).
struct SubmergedSection {
  double x_m = 0;                       // hull frame
  std::vector<HalfContour> lobes;       // each from the centre plane to the waterline or back
  double area_m2 = 0;                   // both sides
  double half_beam_wl_m = 0;            // half-breadth at the waterline (0 if the section does not pierce it)
  double depth_m = 0;                   // deepest point below the waterline
  double centroid_z_m = 0;              // vertical centroid of the area (<= 0)
  bool pierces_waterline() const { return half_beam_wl_m > 0; }
};

SubmergedSection submerged_section(const HullStation& st, double waterline_z_above_base);

// Draft at x for a mean draft at midship and trim = T_aft - T_fwd (positive by the stern).
double draft_at(const Hull& hull, double x_m, double draft_mid_m, double trim_m);

// InputError (naming the hull file, the draft and the station) if the waterline at draft and
// trim lies above the highest offset of a station (one of some height, not a point): the hull
// description ends below the water there, so its sections would be closed, not cut by the
// waterline. Called by hydrostatics() and make_strip_model().
void check_waterline_below_hull_top(const Hull& hull, double draft_mid_m, double trim_m);

struct Hydrostatics {
  double draft_m = 0, trim_m = 0;
  double volume_m3 = 0;
  double lcb_from_ap_m = 0, lcb_from_midship_pct = 0;  // % of Lpp, + forward
  double kb_m = 0;              // above the base line
  double waterplane_area_m2 = 0;
  double lcf_from_ap_m = 0;
  double bmt_m = 0, bml_m = 0;
  double beam_wl_m = 0;         // largest waterline breadth
  double midship_area_m2 = 0;
  double cb = 0, cm = 0, cwp = 0, cp = 0;
};

// Trapezoidal integration over the stations as given.
Hydrostatics hydrostatics(const Hull& hull, double draft_mid_m, double trim_m = 0.0);

}  // namespace propwave
