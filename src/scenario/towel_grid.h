// The towel's constraint solver: the cloth's Gauss-Seidel projections (eq. 2.3-2.6,
// cloth/constraints.h) for one grid cloth, in the cloth's own order, on padded planes
// whose vector lanes load a grid row whole.
//
// Why: the cloth's wide kernels load each group of 8 consecutive constraints of a
// colour batch by windows and permutes (projection_plan.h); on a 24 x 24 towel a
// third of the groups are irregular (one at a time) or need blends, and at the
// physics rate (500 Hz, 5 passes, 3218 constraints) the solve was half the towel's
// cost. Here each batch is split by the constraint's step on the grid (along a row
// by 1 or 2, along a column by 1 or 2, either diagonal) and, along a row, by the
// column's phase; each part is laid out by rows: lane l of an op takes column
// c0 + (a fixed pattern of l) of one row, so its ends load as whole vectors (along a
// row: one window of 2W slots, deinterleaved by shuffles). Rows are padded to
// `stride` slots; padding slots hold a weight of 0, and lanes without a constraint of
// the batch a stiffness of 0, so they move nothing. A batch shares no particle, so
// its parts may go in any order: the result is the cloth's scalar solver's
// (kernels::projectRange over the model's order), bit for bit, at 4 lanes (SSE2) or 8
// (AVX), and so the towel's traces are what they were with the cloth's solver.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::scenario {

struct TowelGrid {
  int cols = 0, rows = 0;  // the grid (particle index = r · cols + c)
  int stride = 0;          // slots per padded row (a multiple of 8)
  int width = 4;           // lanes: 4 (SSE2) or 8 (AVX)
  // One part of a batch: ops of `width` constraints whose i lie at slots i0 + the
  // kind's lane pattern, j at i + dj. Parts go in the model's batch order.
  struct Colour {
    int kind = 0;  // 0: lanes consecutive; 1: row pairs (c, c+1) interleaved; 2: (c, c+2) in pairs
    int dj = 0;    // slot of j minus slot of i
    int first_op = 0, ops = 0;
  };
  std::vector<Colour> colours;      // the parts, in projection order
  std::vector<std::int32_t> op_i0;  // (ops) first slot of each op's window
  std::vector<float> rest, k;       // (ops · width) each lane's rest length (m) and stiffness (0: none)
  std::vector<std::int32_t> lane_of;  // (m) each constraint's lane (op · width + lane)
  // Planes x, y, z, w of rows · stride + 2 · stride slots each (the last two rows pad
  // the windows that reach past the grid), 32-byte aligned from planes_off.
  int plane = 0;
  std::vector<float> planes;
};

// The solver for a world whose only cloth is a grid of cols x rows made by
// addGridCloth (each constraint between particles one or two apart along a row or a
// column, or one apart diagonally; every constraint in a colour batch). False, and
// `grid` unusable, if the model is not one.
// width: 0 = the widest this CPU runs (8 with AVX), else 4.
bool buildTowelGrid(const cloth::ClothModel& model, const cloth::ClothState& state, int cols, int rows,
                    TowelGrid& grid, int width = 0);

// `iterations` passes over every constraint, as cloth::solveConstraints; stiffness from
// state.k_live as it was when the grid was built (the towel does not tear), inverse
// weights from state.w now. Moves state.x. Allocates nothing.
void solveTowelGrid(TowelGrid& grid, cloth::ClothState& state, int iterations, float relaxation);

}  // namespace sticky::scenario
