// Cutting and stitching by finger swipes (thesis ch. 4: "cut or sew cloth by simple
// finger swipe gestures along cloth surfaces"). Both edit the topology between
// frames (topology_edit.h). Paths are polylines of world points (x, y): the swipe as
// it lies on the floor plane; cloth is cut or sewn where it lies under it, in every
// layer.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cloth/cloth_world.h"

namespace sticky::cloth {

struct EditReport {
  bool ok = false;
  std::string reason;  // why nothing was done; empty when ok
  int particles = 0;   // cut: particles split; stitch: stitches made
};

// Cuts along the path: every particle nearer to the path than its longest stretch or
// shear rest length, with triangles on both sides of the path there, is split along
// the line of its nearest path segment (splitParticle), so the cut runs through
// particles and both sides keep whole triangles (and their area). Stuck particles
// are not split. A path of fewer than two points or of zero length is refused.
EditReport cutAlongPath(ClothWorld& world, const std::vector<std::array<double, 2>>& path_xy);

// Stitches along the path: boundary particles (on an edge of one triangle only)
// within reach_m of the path, on opposite sides of it, are joined pairwise (each to
// its nearest on the other side, at most 2·reach_m apart, not already linked) by
// zero-length stretch constraints that never tear. Refused as cutAlongPath, and when
// no pair is found.
EditReport stitchAlongPath(ClothWorld& world, const std::vector<std::array<double, 2>>& path_xy,
                           double reach_m);

}  // namespace sticky::cloth
