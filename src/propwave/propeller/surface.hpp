#pragma once
// Closed triangulated surfaces of a propeller: each blade (suction and pressure sides, closed
// at the root and the tip) and the hub (a closed cylinder); every shell is watertight (each
// edge shared by exactly two triangles, outward normals). For CFD meshing: the blades start
// inside the hub so that the shells overlap.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "propwave/propeller/geometry.hpp"

namespace propwave {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  void append(const TriangleMesh& other);
  double volume() const;                 // signed, > 0 for outward normals
  bool is_closed_manifold() const;       // every undirected edge used exactly twice, consistently
};

TriangleMesh blade_surface(const PropellerGeometry& g, int blade, int radial = 30, int chordwise = 40);
TriangleMesh hub_surface(const PropellerGeometry& g, int around = 72);
TriangleMesh propeller_surface(const PropellerGeometry& g, int radial = 30, int chordwise = 40);

}  // namespace propwave
