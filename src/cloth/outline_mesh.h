// Meshing a simple polygon into well-shaped triangles: CGAL's 2D constrained Delaunay
// mesher (Debian's libcgal-dev, header-only, used in this one file). Chosen because
// it is a maintained, Debian-packaged implementation of Delaunay refinement with
// both a shape bound (minimum angle) and a size bound (longest edge), which is exactly
// "a well-shaped mesh at the chosen resolution"; Shewchuk's Triangle, the other usual
// choice, is not in Debian's main archive, and a hand-written refiner was ruled out.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sticky::cloth {

struct PolygonMesh {
  bool ok = false;
  std::string reason;                           // why meshing failed; empty when ok
  std::vector<std::array<double, 2>> vertices;  // xy, m (the polygon's corners first)
  std::vector<std::array<int, 3>> triangles;    // vertex indices, counter-clockwise
};

// Triangulates the inside of a simple counter-clockwise polygon (xy, m) with every
// triangle's edges at most max_edge_m and its angles at least about 20.7 degrees
// (CGAL's shape bound 0.125), Steiner points added on the outline as needed.
PolygonMesh meshPolygon(const std::vector<std::array<double, 2>>& polygon_xy, double max_edge_m);

}  // namespace sticky::cloth
