// Hierarchical strain limiting for grid cloths (after Müller 2008, "Hierarchical
// Position Based Dynamics", coarsened along grid lines): the plain strain limit
// (stretch_limit.h) moves a correction one constraint per pass, so a 128 x 128 cloth
// hung from two fingers and jerked keeps 20-60% stretch after 4 passes a substep.
// Here coarse constraints along the grid lines carry the correction along first.
//
// Two families of levels, one per direction. Along the columns (family 0), level k
// keeps every other row of level k-1 (and always the last), all columns, down to two
// rows; its constraints join neighbouring kept particles of each column. Along the
// rows (family 1) likewise with columns. Coarsening both directions at once (the
// paper's 2D hierarchy) was tried first and measured weaker: a wrinkled cloth's odd
// columns hang as separate chains that no coarse level of a 2D hierarchy contains
// (peak stretch 0.26 against 0.16 here at 128 x 128, 1 x 8). Particles are real, none
// is added. A coarse constraint's rest length is the sum of the level-0 rest
// distances along its grid line (the longest the line can be if every fine constraint
// holds), so a coarse limit never forbids a shape the fine limit allows; it is
// one-sided like the fine limit (it only ever shortens), so the coarse levels add no
// bending or compression stiffness.
//
// A sweep, per family: remember the positions, then coarsest level first: project
// level k's constraints (Gauss-Seidel, a few passes), then move each particle of the
// next finer level that level k does not keep by the linear interpolation (in grid
// index along its line) of the displacements since the family began of the two kept
// particles around it; then the next finer level. Then level 0: the plain limit's
// passes (limitStretch, the wide kernels). Stuck and fixed particles (w = 0) are never
// moved; their displacement is 0, so interpolation near a finger fades out.
//
// Built only while the option is on (O(n log n) memory: about 2 n coarse constraints,
// some 1 MB at 128 x 128): ensureStretchHierarchy (cloth_world.h), which stepWorld
// calls before its substeps when stretch_limit and stretch_limit_levels are > 0,
// appends the levels of the grid cloths added since it last ran, and keeps them; a
// world that never turns the option on holds none. Meshes get no coarse levels (the plain limit only). Switched
// off for the whole world once anything has torn (state.tears > 0: the grid lines no
// longer hold); nothing is built from then on.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

// One coarse level (k >= 1) of one family, over every grid cloth in the world.
struct StretchLevel {
  // (c) the level's one-sided constraints: endpoint particles and rest length, m
  // (the level-0 path length between them along their grid line).
  std::vector<std::int32_t> ci, cj;
  std::vector<float> rest;
  // (f) the particles of the next finer level that this level does not keep, and for
  // each (2f) the two kept particles around it on its line and their weights (sum 1).
  std::vector<std::int32_t> fine;
  std::vector<std::int32_t> from;
  std::vector<float> weight;
};

struct StretchHierarchy {
  // family[0]: along the columns (rows coarsened); family[1]: along the rows.
  // family[d][k - 1] is level k; coarser levels last.
  std::vector<StretchLevel> family[2];
  int end_particle = 0;        // one past the largest particle index used
  std::vector<float> x_start;  // (3 · end_particle) positions when a family's sweep began
  int cloths_built = 0;        // the world's cloths (grid or not) already appended, in order
};

// Appends the coarse levels of the grid cloth whose particle (r, c) is
// first + r · cols + c (rows, cols >= 2) to h. Needs model.rest_x for those
// particles; a cloth without finite rest positions gets no levels. Allocates.
void appendGridToStretchHierarchy(const ClothModel& model, int first, int rows, int cols, StretchHierarchy& h);

// The coarse part of a sweep: for each family, levels min(levels, built) down to 1,
// passes Gauss-Seidel passes each (scalar, in build order), interpolation to the next
// finer level after each. Coarse constraints longer than (1 + coarse_scale · limit) ·
// path length are shortened (coarse_scale 1: the fine limit's). At levels 1 to
// smooth_levels a particle the level does not keep is put at the interpolation of the
// two kept particles' positions, not moved by their displacements: the line is made
// straight over 2^smooth_levels fine links (a bending filter: see StepSettings). The level-0 passes (limitStretch) are the caller's. Does nothing
// once anything has torn. Scalar: the same at every simd width. O(n log n); allocates
// nothing.
void limitStretchCoarse(const ClothModel& model, ClothState& state, StretchHierarchy& h, float limit, int levels,
                        int passes, float coarse_scale = 1.0f, int smooth_levels = 0);

}  // namespace sticky::cloth
