// StepSettings: how one frame of the cloth world is stepped. Defaults are the
// thesis's (§2.4: 5 iterations per frame) at a 60 Hz frame.
#pragma once

#include <array>

namespace sticky::cloth {

struct StepSettings {
  double frame_dt_s = 1.0 / 60.0;       // fixed frame time the application steps with
  int iterations = 5;                   // constraint passes per substep (§2.4); 0 = none
  int substeps = 1;                     // substeps per frame of frame_dt_s
  // A frame longer than substeps · max_substep_dt_s (a frame-time spike) is split
  // into more substeps of at most this length...
  double max_substep_dt_s = 1.0 / 60.0;
  // ...but never more than this many; time beyond max_substeps · max_substep_dt_s is
  // dropped (the cloth slows down rather than taking one huge, unstable step).
  int max_substeps = 16;
  std::array<float, 3> gravity{0.0f, 0.0f, -9.81f};  // world frame, m/s^2
  // Air drag, 1/s: the implicit velocity is scaled by (1 - air_drag · h) each substep.
  float air_drag = 0.5f;
  // Over-relaxation of each projection, [1, 2): 1 = the thesis's plain projection.
  float relaxation = 1.0f;
  // Lanes of the projection kernel: 0 = preferredWidth() (8 with AVX2, else 4); 1, 4,
  // 8 (AVX2), 16 (AVX-512F) force one (falling back to the widest the CPU has below
  // it). Results are bit-identical at every width: this changes speed only.
  int simd_width = 0;
  // Long-range attachments to fixed particles (inv_mass 0), applied after each
  // substep's constraint passes: a hanging cloth then cannot stretch beyond its rest
  // length however few the iterations (plain Gauss-Seidel needs O(side^2) passes).
  // Off by default: the thesis's solver. Stuck particles are never moved by one; all
  // tethers switch off once anything has torn.
  bool tethers = false;
  // Long-range attachments to the particles fingers and pins hold (anchor_tethers.h),
  // applied after each substep's constraint passes (and the fixed-particle tethers):
  // a cloth held by moving fingers then cannot sag beyond its rest shape. Off by
  // default (the thesis's solver); like tethers, they switch off once anything tears.
  bool anchor_tethers = false;
  // Strain limiting (stretch_limit.h): after each substep's passes (and tethers),
  // stretch constraints longer than (1 + stretch_limit) · rest are shortened to that,
  // in up to stretch_limit_passes passes. 0 = off (the thesis's solver).
  float stretch_limit = 0.0f;
  int stretch_limit_passes = 8;
  // Hierarchical strain limiting (stretch_hierarchy.h): with stretch_limit > 0, each
  // sweep first limits up to this many coarser levels of each grid cloth's columns,
  // then of its rows (every other particle of a line kept per level, coarsest first,
  // stretch_limit_coarse_passes passes each, corrections interpolated along the line),
  // then runs the stretch_limit_passes passes above. 0 = off (the plain limit); more
  // levels than a line has use all of its own (7 for 128 particles). Meshes and torn
  // worlds get the plain passes only. Scalar (the passes stay on the wide kernels).
  int stretch_limit_levels = 0;
  int stretch_limit_coarse_passes = 2;
  // Sweeps a substep (each: the coarse levels if on, then stretch_limit_passes passes).
  int stretch_limit_sweeps = 1;
  // The coarse levels limit to (1 + stretch_limit_coarse_scale · stretch_limit) times
  // their path length; 1 = the fine limit (the hierarchy as built). Below 1 they also
  // see stretch that a grid-scale zigzag hides from a chord: a column whose particles
  // alternate sideways has links 11-17% long under chords within 4%
  // (stretch_hierarchy.h). Only with stretch_limit_levels > 0.
  float stretch_limit_coarse_scale = 1.0f;
  // Straightening in the coarse levels 1 to this (with stretch_limit_levels > 0): each
  // particle a level does not keep is put on the straight line between its two kept
  // neighbours instead of following their displacements, so every line is straight
  // over 2^this fine links after each sweep's coarse part (the fine passes and the next
  // substep bend it again). It removes the grid-scale zigzag that the coarse chords
  // cannot see, but it is a bending filter: the cloth is stiff at wavelengths of up to
  // 2^this spacings (2 at 128 x 128: 31 mm). 0 = off.
  int stretch_limit_smooth_levels = 0;
  // Hold patches (hold_patch.h): with stretch_limit > 0 and this > 0, after each
  // substep's sweeps the stretch constraints within this rest distance (m) of a held
  // particle get stretch_limit_hold_passes passes more. 0 = off.
  float stretch_limit_hold_radius_m = 0.0f;
  int stretch_limit_hold_passes = 16;
  // Particle-particle repulsion (repulsion.h, thesis ch. 4): pairs closer than this
  // (m, the cloth's thickness) are pushed apart to it, within a cloth and between
  // cloths, so layers rest one on another and a cloth can hang on a line of
  // particles. 0 = off (the thesis's solver, in which cloths pass through each
  // other). Pairs are found once a substep; each constraint pass is followed by a
  // repulsion pass and a collision pass. One pass after all of them was not enough:
  // a layer lying on the floor takes half of each push and the floor undoes it, so
  // an 8 mm stack rested 2.55 mm apart (about g·h² short), and a cloth falling onto
  // a line was pulled through it by its sides within one substep's passes.
  float repulsion_m = 0.0f;
  float repulsion_friction = 0.3f;      // fraction of a pair's sliding removed, [0, 1]
  bool floor = true;                    // collide with the floor plane z = floor_z_m
  float floor_z_m = 0.0f;
  float surface_offset_m = 0.002f;      // §2.4.3: particles are kept this far off surfaces
  float friction = 0.5f;                // §2.4.3 on the floor: fraction of the tangential
                                        // motion removed on contact, [0, 1] (each Collider
                                        // carries its own)
  bool tearing = true;                  // §2.3.5 tearing on/off
  int max_tears_per_frame = 64;         // cap; the most stretched tear first
  // Tear only in frames in which some finger moved (tearing stops when fingers stop).
  bool tear_only_while_fingers_move = true;
};

}  // namespace sticky::cloth
