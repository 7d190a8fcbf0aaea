// Cloth measures for tests, scenarios and benchmarks. They read (model, state) and may
// allocate; never call them inside a step.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

// Which particles a measure looks at: those of one cloth (cloth >= 0) or all (-1).
struct Selection {
  int cloth = -1;
};

// Area of the convex hull of the selected particles projected on the xy plane, m^2.
double footprintArea(const ClothModel& model, const ClothState& state, Selection sel = {});
// Mean position of the selected particles, world frame, m.
std::array<double, 3> centroid(const ClothModel& model, const ClothState& state, Selection sel = {});
// Angle from world +x of the major principal axis of the selected particles' xy
// positions, radians in (-pi/2, pi/2].
double principalAxisAngle(const ClothModel& model, const ClothState& state, Selection sel = {});
// Sizes of the connected pieces (particles linked by alive stretch or shear
// constraints), largest first. Selected particles only.
std::vector<int> pieceSizes(const ClothModel& model, const ClothState& state, Selection sel = {});

// Total area of the selected cloth's visible triangles (no torn edge), summed in 3-D
// over the current positions, m^2. The thesis's tearing removes constraints and so
// drops the triangles beside a tear; splitting tears keep every triangle.
double triangleArea(const ClothModel& model, const ClothState& state, Selection sel = {});

// Variance of the selected particles' heights (z, world frame), m^2.
double heightVariance(const ClothModel& model, const ClothState& state, Selection sel = {});

// How far apart stacked layers lie: for each selected particle with another particle
// below it (xy distance under radius_xy_m, z no higher) that is not its neighbour in the
// cloth (another cloth, or more than 3 radius_xy_m apart at rest: model.rest_x), the
// height over the highest such particle; the median of those heights, m. NaN when no
// particle lies over another. Without repulsion a fold or a stack lies at one height
// (about 0); with it, about the thickness. O(n log n).
double layerGap(const ClothModel& model, const ClothState& state, double radius_xy_m, Selection sel = {});

struct StretchStats {
  double max = 0;   // max over alive constraints of (|d| - r)/r
  double mean = 0;  // mean over alive constraints of |(|d| - r)/r|
  int count = 0;
};
// Over alive constraints of type `type` with rest > 0 (selected cloth only).
StretchStats stretchStats(const ClothModel& model, const ClothState& state,
                          ConstraintType type = ConstraintType::Stretch, Selection sel = {});

// FNV-1a over positions, previous positions, stuck counts and alive flags: equal
// hashes mean bit-identical states.
std::uint64_t stateHash(const ClothState& state);

// True if every position is finite.
bool allFinite(const ClothState& state);

// Kinetic energy of the free particles, J: the sum of ½ m |x - x_prev|² / h², h the
// last substep (the implicit Verlet velocity). Stuck and fixed particles are left
// out; 0 before the first step.
double kineticEnergy(const ClothModel& model, const ClothState& state);

}  // namespace sticky::cloth
