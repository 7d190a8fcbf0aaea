// A cloth from a triangle mesh in a horizontal plane (an arbitrarily shaped cloth,
// thesis ch. 4): stretch constraints on the triangles' edges, bend constraints across
// every edge two triangles share (between the two vertices opposite it); no shear
// (triangles hold their shape through their edges).
#pragma once

#include <array>
#include <vector>

#include "cloth/cloth_world.h"

namespace sticky::cloth {

struct MeshDef {
  std::vector<std::array<double, 2>> vertices;  // xy, world, m
  std::vector<std::array<int, 3>> triangles;    // counter-clockwise vertex indices
  float z_m = 0.002f;                           // height of the plane, m
  float mass_kg = 0.2f;                         // whole cloth, spread by vertex area share
  ClothMaterial material;
};

// Appends the mesh as a cloth on top of all others (invalidates pointers into the
// world's arrays). Invalid defs (no triangle, an index out of range, a degenerate
// triangle, non-finite numbers) give an invalid id. ClothInfo::cols and rows are 0:
// grid measures do not apply.
ClothId addMeshCloth(ClothWorld& world, const MeshDef& def);

}  // namespace sticky::cloth
