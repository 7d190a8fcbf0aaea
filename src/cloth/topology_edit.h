// Topology edits between frames: a particle split in two along a plane (tearing that
// keeps area, cutting), a new constraint between two particles (stitching). They
// change the model: particles and constraints are appended, constraint ends and
// triangle corners re-pointed. So they run outside stepWorld, may allocate, and
// invalidate pointers into the world's arrays (ClothId and AnchorId stay valid).
//
// Appended particles lie after every cloth's slice (ClothInfo::first_particle +
// n_particles); cloth_of names their cloth and ClothInfo::split_particles counts
// them. Appended constraints lie after the coloured batches (the solver projects
// them one at a time); a colour batch stays valid when an end is re-pointed to a new
// particle, since that particle appears in no other constraint of the batch.
#pragma once

#include <array>

#include "cloth/cloth_world.h"

namespace sticky::cloth {

struct SplitResult {
  int particle = -1;   // the new copy of the split particle; -1 = not split
  int moved_tris = 0;  // triangles now using the copy
  int duplicated = 0;  // constraints copied because both sides share them
};

// Splits particle v along the plane through point_world with normal n_world (the
// direction matters only for which side gets the copy): triangles at v whose
// centroid lies on the +n side take a new copy v' of v, the others keep v. A
// constraint at v goes with the side whose triangles hold its other end; one that
// both sides' triangles hold (an edge along the plane) is duplicated, so both sides
// keep whole triangles and so their area; one that no triangle holds (bend, the
// second shear diagonal) goes by the side its midpoint lies on. Bends whose two
// spanned stretch constraints no longer meet are removed. v's mass is shared by
// triangle count. Not split (particle -1): v stuck to an anchor, or all its
// triangles on one side.
SplitResult splitParticle(ClothWorld& world, int v, const std::array<float, 3>& point_world,
                          const std::array<float, 3>& n_world);

// Appends a constraint between particles i and j (i != j) of the given type with
// rest length rest_m and the given stiffness; it never tears. Returns its index.
int addLinkConstraint(ClothWorld& world, int i, int j, float rest_m, ConstraintType type,
                      float stiffness);

// For each particle, whether it lies on a boundary edge (an edge of exactly one
// visible triangle), (n).
std::vector<char> boundaryParticles(const ClothWorld& world);

}  // namespace sticky::cloth
