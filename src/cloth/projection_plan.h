// ProjectionPlan: how the wide (8- and 16-lane) projection kernels load each group of
// constraints, derived from the model's colour batches, plus the solver's scratch
// copy of the positions as planes.
//
// Why: on this machine's CPU (AMD EPYC, Zen 4) AVX2/AVX-512 gathers and scatters are
// no faster than loading lane by lane (measured: 16 lanes by gather/scatter 190 M
// projections/s, 8 by gather 160, SSE2 lane by lane 210), so a wide kernel only pays
// where a group's particles can be loaded as whole vectors. In a grid's colour
// batches the 2W particles of a group of W consecutive constraints mostly lie in a
// few runs of consecutive indices (vertical stretch and bend: two; horizontal stretch
// and bend: one of 2W; shear: two, with i and j swapped in pairs; groups across a row
// end: up to four). Such a group is loaded as K windows of W particles per plane
// (K = 3 for 8 lanes, 4 for 16), its lanes picked by permutes in registers, and the
// windows stored back whole, blended with what they held; the plan stores the
// windows and the permutations. Other groups ("generic") go one at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"

namespace sticky::cloth {

// One width's plan: groups tile each colour batch from its start, W constraints each;
// the constraints after a batch's last whole group are projected one at a time.
struct PlanLanes {
  int width = 0;                          // W: 8 or 16
  int windows = 0;                        // K: windows of W particles per group, 3 or 4
  std::vector<std::int32_t> first_group;  // (batches + 1) index of each batch's first group
  // (K per group) first particle of each window, disjoint, in [0, n - W]; a group
  // with window 0 at -1 is generic. Unused windows repeat the last used one.
  std::vector<std::int32_t> window;
  // (2W + K·W per group) bytes: gi (W), gj (W): lane l's particle i (j) as a position
  // in the windows laid end to end, [0, K·W); q (K·W): for each window position, the
  // lane of [i results | j results] that holds it, [0, 2W), or 0xFF: keep the value.
  std::vector<std::uint8_t> perm;
  // (per group) how the kernel moves its lanes (PlanKind), chosen when planned.
  std::vector<std::uint8_t> kind;
};

// How a planned group's lanes are moved, cheapest first. Every kind gives the same
// values; the special ones skip permutes the general one would do.
enum PlanKind : std::uint8_t {
  kPlanGeneric = 0,    // one at a time
  kPlanIdentity = 1,   // i = window 0 in order, j = window 1 in order: no permutes
  kPlanPairs = 2,      // one run of 2W: (i, j) = (a + 2l, a + 2l + 1), horizontal stretch
  kPlanPairs2 = 3,     // one run of 2W: i = a + 4(l/2) + l%2, j = i + 2, horizontal bend
  kPlanFull2 = 4,      // two windows wholly held by the group, any order: permutes, no blends
  kPlanWindows = 5,    // up to 2 windows (K = 2 or 4: up to K), partly held: permutes and blends
  kPlanWindows3 = 6,   // 3 windows (8 lanes only, K = 3): permutes and blends
};

struct ProjectionPlan {
  int constraints = -1;                 // model.constraints() the plan was built for
  int batches = -1;                     // model.batch_begin.size() it was built for
  PlanLanes lanes8, lanes16;
  std::vector<std::int32_t> stretch;    // (s) the stretch constraints, model order (strain limiting)
  // (batches) 1: every constraint of the batch is a stretch one, 2: some are, 0: none.
  std::vector<std::uint8_t> batch_stretch;
  // Solver scratch, valid only inside solveConstraints: positions as planes x, y, z
  // (n floats each, world frame, metres), then the inverse weights (n), each plane
  // `stride` floats long (n rounded up to 16) from a 64-byte boundary (planesOf).
  int stride = 0;
  std::vector<float> planes;  // (4 stride + 16)
};

// The 64-byte aligned start of the plan's planes.
float* planesOf(ProjectionPlan& plan);

// Builds the plan for the model's batches and sizes the scratch. O(m log W).
void buildProjectionPlan(const ClothModel& model, ProjectionPlan& plan);

// True if the plan matches the model's constraint and batch counts. A plan that
// matches but whose endpoints changed since (a constraint re-pointed) is still safe:
// the kernels check each group's endpoints against it and fall back to one at a time.
bool projectionPlanCurrent(const ClothModel& model, const ProjectionPlan& plan);

}  // namespace sticky::cloth
