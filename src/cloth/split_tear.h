// Tearing that conserves area (thesis ch. 4, "a more accurate model of tearing would
// ... conserve total area"): a stretch or shear constraint stretched past its
// threshold splits one of its ends along the plane perpendicular to it, so the
// material parts at that particle and both sides keep whole triangles. Constraints
// that are no triangle's edge (bends, the second shear diagonal of a cell) are
// removed as in §2.3.5: they hold no area.
#pragma once

#include "cloth/cloth_world.h"

namespace sticky::cloth {

// One splitting-tear pass over the world, between frames (it edits the topology:
// see topology_edit.h). Overstretched triangle edges (|d| > tear_ratio · rest), most
// stretched relative to their threshold first, at most max_tears of them: each
// splits its free end (the first end if both are free) with the plane through it
// normal to the constraint; where neither end can split (both stuck, or every
// triangle on one side) the edge stays for this frame (removing it would drop the
// area of its triangles). Returns the number of constraints split or removed.
int tearBySplitting(ClothWorld& world, int max_tears);

}  // namespace sticky::cloth
