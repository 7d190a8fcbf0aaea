// Towel contact: two-way frictional contact between the particles of a Verlet cloth
// and MuJoCo geoms (issue 13). Run once per MuJoCo step, between mj_step1 and
// mj_step2, after the cloth has stepped by the same h:
//   1. detect   particles (spheres of the towel's thickness radius) against the geoms'
//               exact shapes, posed as MuJoCo has them now (geom_xpos, geom_xmat);
//   2. normal   every overlap is resolved along the geom's outward normal (summed over
//               the particle's contacts, so a particle squeezed between two fingertips
//               is pushed by both equally); then static geoms (the table) push out once
//               more, so a particle never ends inside them; the push-out is inelastic
//               (x_prev follows it, so no separating velocity is left);
//   3. friction Coulomb on the particle's motion over the step relative to the geom's
//               surface (its point velocity from MuJoCo): static while the tangential
//               correction stays within mu·(normal correction), kinetic (clamped to it)
//               beyond. A particle's contacts are solved together, a few Gauss-Seidel
//               passes with accumulated clamps, so in a squeeze the contact with the
//               larger limit wins (a fingertip drags a towel pressed to the table only
//               if mu_tip·F exceeds mu_table·(F + weight));
//   4. feedback each contact's change dv of the particle's velocity (x - x_prev)/h is
//               the impulse m·dv on a particle of mass m; the
//               opposite impulse goes onto the geom's body at the contact point, as
//               force and torque about the body's centre of mass, held in a per-body
//               wrench that applyTowelWrenches adds into xfrc_applied for the coming
//               step (replacing only what it added last step).
// Friction coefficient of a contact: max(towel's own, geom_friction[0]), MuJoCo's rule
// for two geoms (mj_contactParam takes the larger of the two frictions).
// The normal correction of a squeezed particle acts as a spring: of stiffness m/h^2
// per particle between two fingertips, and of the towel's compression stiffness
// (settings) between a fingertip and the table: a pressing fingertip sinks into the
// towel until the particles under it carry its force.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::scenario {

struct TowelContactSettings {
  float particle_radius_m = 0.002f;  // half the towel's thickness (a 4 mm terry towel): a
                                     // particle touches a geom when its centre is closer
  float towel_friction = 0.3f;       // the towel's own sliding friction (cotton); a contact
                                     // takes max(this, the geom's), MuJoCo's rule
  int friction_passes = 4;           // Gauss-Seidel passes over one particle's contacts
                                     // whose normals disagree (parallel ones: exact)
  // Damping of a squeeze (a particle between a moving geom and another): the moving
  // geom's normal correction grows by this times its approach over the step. Without
  // it a fingertip resting on the towel bounces on the m/h^2 springs for ever. 4 damps
  // a 0.14 kg fingertip on five 0.8 g particles at about 0.4 of critical.
  float squeeze_damping = 4.0f;
  // Compression stiffness of the towel between a moving geom and a static surface,
  // N/m per m^2 of towel (pressure per compression): 1e7 compresses a terry towel
  // 1 mm under 1 N on 1 cm^2. Used where it is stiffer than the projection's m/h^2,
  // which alone is so soft (43 N/m a particle for a 0.1 kg 24x24 towel at 2 ms) that
  // a fingertip presses through to the table and MuJoCo's tip-table contact, not
  // the towel, carries its force.
  float compression_stiffness_n_per_m3 = 1e7f;
  // ...but a body's summed compression stiffness stays below this times M/h^2 (M its
  // mass as MuJoCo sees it, 1/body_invweight0; the sum over every particle its
  // bounding disc could cover): the force goes to MuJoCo explicitly, stable for
  // k h^2/M well below 1 (and the damping's 4 k h^2/M below 2).
  float body_stiffness_ratio = 0.5f;
  // Particles lying on a static, unrotated box (the table) and near nothing else go
  // four at a time (AVX, where the CPU has it); false: every particle by the general
  // path. The same bits either way (towel_contact.cpp); the switch is for the tests.
  bool vector_path = true;
};

// What the towel can touch: geom ids and their constants. Built once per MuJoCo model.
struct TowelContactModel {
  std::vector<int> geom;             // (g) MuJoCo geom ids, movable bodies' first, static last
  std::vector<int> body;             // (g) the geom's body
  std::vector<float> mu;             // (g) combined sliding friction, max(towel, geom)
  std::vector<std::uint8_t> fixed;   // (g) 1: its body is welded to the world (never moves)
  std::vector<std::uint8_t> tip;     // (g) 1: a fingertip (held_particles counts its sticks)
  // (g) cap on one particle's compression stiffness against the geom, times h^2 (kg):
  // body_stiffness_ratio · M / (particles its bounding disc covers), M = the body's
  // mass as MuJoCo sees it (1/body_invweight0), so all it can press at once stay
  // below body_stiffness_ratio · M/h^2.
  std::vector<double> k_cap;
  int nbody = 0;                     // the MuJoCo model's nbody
  float radius_m = 0.002f;           // particle radius (settings)
  int passes = 4;                    // friction passes (settings)
  float damping = 4.0f;              // squeeze damping (settings)
  double compression_k = 0;          // compression stiffness of one particle's patch, N/m
  bool vector_path = true;           // settings
};

// Everything one contact step computes. Sized once; the step allocates nothing.
struct TowelContactState {
  // Per body, this step's wrench from the towel (6 nbody): force (N) then torque about
  // the body's centre of mass xipos (N·m), world frame, constant over the step.
  std::vector<double> body_wrench;
  // What applyTowelWrenches last added into xfrc_applied (6 nbody), to replace it.
  std::vector<double> written;
  std::vector<std::uint8_t> tip_stick;  // (n) 1: in static friction with a fingertip now
  std::vector<int> candidates;          // (<= g) geom slots near the towel this step
  std::vector<int> chunk_candidates;    // (<= g) ...near one chunk of particles (scratch)
  // (6 · chunks) each broad-phase chunk's box of particle centres this step, world, m:
  // lo xyz then hi xyz; chunks of consecutive particle indices (towel_contact.cpp).
  std::vector<double> chunk_box;
  std::vector<std::array<double, 6>> geom_vel;  // (g) angular, linear velocity at geom_xpos, world
  std::vector<std::uint8_t> plain_box;  // (g) 1: a candidate that is a static, unrotated box (the vector path)
  // This step's totals, world frame, N·s: the momentum the contacts gave the particles
  // (from their positions as stored, floats) and the impulse given to the bodies.
  std::array<double, 3> particle_impulse{0, 0, 0};
  std::array<double, 3> body_impulse{0, 0, 0};
  int contacts = 0;                     // particle-geom contacts this step
  int sticking = 0;                     // particles in static friction with a fingertip
};

// The model for `geoms` (MuJoCo geom ids; `tips` a subset, the fingertips), for a
// towel whose particles each stand for particle_area_m2 of it.
TowelContactModel makeTowelContactModel(const mjModel* m, const std::vector<int>& geoms,
                                        const std::vector<int>& tips, double particle_area_m2,
                                        const TowelContactSettings& s = {});
TowelContactState makeTowelContactState(const TowelContactModel& tm, int particles);

// Steps 1-4 above for a cloth that has just stepped by h_s (x: after the step, x_prev:
// before it). Assumes d's positions and velocities are current (after mj_step1 or
// mj_forward). Moves particles, fills the wrenches and totals; does not touch d.
void collideTowel(const TowelContactModel& tm, TowelContactState& ts, const mjModel* m, const mjData* d,
                  const cloth::ClothModel& cm, cloth::ClothState& cs, double h_s);

// xfrc_applied += body_wrench - written; written = body_wrench. Other users' forces in
// xfrc_applied are left as they are.
void applyTowelWrenches(TowelContactState& ts, mjData* d);

// Signed distance (m) from world point p to geom g's surface as posed in d, and the
// outward unit normal n (world). Sphere, capsule, cylinder, box and plane are exact;
// an ellipsoid or a mesh is taken as its box (geom_size); a height field is never
// touched (returns +inf).
double geomDistance(const mjModel* m, const mjData* d, int g, const double p[3], double n[3]);

}  // namespace sticky::scenario
