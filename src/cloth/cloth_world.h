// ClothWorld: many cloths in one model/state pair (particles and constraints of every
// cloth appended to the same flat arrays), the anchors that hold them and the scene
// colliders. Cloths have a layer order: a newer cloth lies on top.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cloth/anchor_tethers.h"
#include "cloth/anchors.h"
#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"
#include "cloth/colliders.h"
#include "cloth/hold_patch.h"
#include "cloth/projection_plan.h"
#include "cloth/repulsion.h"
#include "cloth/stretch_hierarchy.h"

namespace sticky::cloth {

// A cloth handle. Cloths are never removed, so the index alone stays valid.
struct ClothId {
  std::int32_t index = -1;
  bool valid() const { return index >= 0; }
};

// How a rectangular grid cloth is made. Particle (r, c), r < rows, c < cols, starts at
// origin + c/(cols-1)·edge_u + r/(rows-1)·edge_v.
struct GridDef {
  int cols = 32, rows = 32;                    // particles per row and per column, >= 2
  std::array<float, 3> origin{-0.5f, -0.5f, 0.002f};  // particle (0, 0), world, m
  std::array<float, 3> edge_u{1.0f, 0.0f, 0.0f};      // row direction and length, m
  std::array<float, 3> edge_v{0.0f, 1.0f, 0.0f};      // column direction and length, m
  float mass_kg = 0.2f;                        // whole cloth, spread evenly
  ClothMaterial material;
  bool shear = true;                           // add shear constraints
  bool bend = true;                            // add bend constraints
  bool fix_first_row = false;                  // row r = 0 fixed in space (a curtain rod)
  bool fix_all = false;                        // every particle fixed (a taut line, a rigid sheet)
  std::array<float, 3> velocity{0, 0, 0};      // initial velocity, m/s
  // Wrinkles (a test bed for smoothing): particle (r, c) is raised by
  // wrinkle_amplitude_m · (1 - cos(2π · wrinkle_waves · c/(cols-1))) / 2 along world +z,
  // and rest lengths are those of this rippled shape, so the cloth is longer than its
  // footprint and cannot lie flat without spreading. 0 = flat (default).
  float wrinkle_amplitude_m = 0.0f;
  int wrinkle_waves = 0;
};

// One cloth's slice of the world arrays.
struct ClothInfo {
  int first_particle = 0, n_particles = 0;
  int first_constraint = 0, n_constraints = 0;
  int first_tri = 0, n_tris = 0;
  int cols = 0, rows = 0;
  int layer = 0;
  int colors = 0;
  float spacing_u_m = 0, spacing_v_m = 0;
  // Particles of this cloth appended after every slice by topology edits (splitting
  // tears, cuts: topology_edit.h); cloth_of names them.
  int split_particles = 0;
  // Area of the cloth's triangles in its rest shape, m^2 (set when the cloth is made).
  double rest_area_m2 = 0;
};

struct ClothWorld {
  ClothModel model;
  ClothState state;
  AnchorSet anchors;
  std::vector<Collider> colliders;
  std::vector<ClothInfo> cloths;
  std::vector<std::int32_t> tear_scratch;  // (m) reserved for the tear stage
  AnchorTethers anchor_tethers;            // long-range attachments to held particles (if enabled)
  ProjectionPlan projection;               // wide-kernel plan of the batches, planes scratch
  RepulsionGrid repulsion;                 // hash grid of the particle-particle repulsion (if enabled)
  StretchHierarchy stretch_hierarchy;      // coarse levels of the grid cloths (only once the option is on)
  HoldPatch hold_patch;                    // stretch constraints near held particles (if enabled)
  int next_layer = 0;
};

// Appends a grid cloth on top of all others; invalidates pointers into the world's
// arrays. Seeds its velocity for a first substep of h_s (see seedVelocity). Invalid
// defs (fewer than 2 rows or columns, non-finite numbers) give an invalid id.
ClothId addGridCloth(ClothWorld& world, const GridDef& def, double h_s = 1.0 / 60.0);

// Appends the coarse levels of the hierarchical strain limit (stretch_hierarchy.h) for
// the grid cloths added since it last ran (all of them the first time) to
// world.stretch_hierarchy; does nothing once every cloth is in, or once anything has
// torn. stepWorld calls it when stretch_limit > 0 and stretch_limit_levels > 0, so
// that frame allocates; call it after adding cloths to keep even that frame free of
// allocation. Allocates only when it appends.
void ensureStretchHierarchy(ClothWorld& world);

// Particle index of (r, c) of a cloth.
inline int gridParticle(const ClothWorld& w, ClothId id, int r, int c) {
  const ClothInfo& ci = w.cloths[id.index];
  return ci.first_particle + r * ci.cols + c;
}

}  // namespace sticky::cloth
