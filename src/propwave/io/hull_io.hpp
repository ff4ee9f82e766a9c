#pragma once
// Reading hull geometry (docs/case-file.md, [hull]):
//  * NMRI offsets (.fix): the body plan format of the Tokyo/Gothenburg workshop files
//    (name line; station count; per station: x and point count, then the half-breadths,
//    then the heights; Fortran list-directed, full scale in m; x from AP, z above base).
//  * station CSV (.csv): columns x, y, z (hull frame, m), one row per point, stations in order
//    of x and each station's points from the keel up.
//  * closed triangulated surfaces (.obj, .stl ascii or binary), sliced into stations.
#include <filesystem>
#include <optional>

#include "propwave/seakeeping/hull.hpp"

namespace propwave::io {

struct MeshFrame {
  // Where the mesh's own axes put the hull frame: hull x = sign * (mesh x - x_ap), hull z = mesh z - z_base.
  double x_ap = 0;     // mesh x of the aft perpendicular
  double lpp = 0;      // Lpp in mesh units (required)
  double z_base = 0;   // mesh z of the base line (keel)
  bool bow_towards_minus_x = false;
  int stations = 41;   // stations cut between the mesh's x extremes
  int heights = 160;   // horizontal lines per station for the half-breadth envelope
};

Hull read_nmri_fix(const std::filesystem::path& path, double lpp_m);
Hull read_station_csv(const std::filesystem::path& path, double lpp_m);
// Slices the surface at 'stations' x positions (cosine-spaced, finer at the ends) and takes,
// on each horizontal line, the largest |y| where the surface crosses it (the outer envelope;
// fine for sections that are single-valued in z, i.e. without tumblehome pockets).
Hull read_mesh(const std::filesystem::path& path, const MeshFrame& frame);

// InputError naming the file unless it exists and has a hull file's extension (.fix, .csv,
// .obj, .stl, any case).
void check_hull_file(const std::filesystem::path& path);

// By extension: .fix, .csv, .obj, .stl (check_hull_file). lpp_m is required for .fix and .csv
// (the files do not carry it); for meshes frame.lpp is used.
Hull read_hull(const std::filesystem::path& path, double lpp_m, const MeshFrame& frame);

}  // namespace propwave::io
