// Scene colliders (§2.4.3): particles inside a shape are projected to its surface plus
// a small offset, and friction scales down the tangential part of their motion
// x_new - x_old. Stuck particles are skipped: a finger may drag cloth into a shape;
// it is pushed out on the first step after release (fig. 2.11).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"
#include "cloth/step_settings.h"

namespace sticky::cloth {

// Pusher: a non-sticky finger (thesis ch. 4, "non-sticky fingers ... for smoothing out
// wrinkles"): the upright half-infinite cylinder over the disc of centre a, radius r;
// a particle inside it is pushed down to a.z - offset (pressed flat under the
// fingertip), and its friction acts on the motion relative to the finger's velocity.
enum class ColliderKind : std::uint8_t { Sphere, Box, Capsule, Pusher };

struct Collider {
  ColliderKind kind = ColliderKind::Sphere;
  std::array<float, 3> a{0, 0, 0};     // sphere/box: centre; capsule: segment start (world, m)
  std::array<float, 3> b{0, 0, 0};     // capsule: segment end (world, m)
  std::array<float, 3> half{0, 0, 0};  // box: half extents along its axes (world x, y, z unless rotated), m
  // Box: rotation from the box's frame to the world, row-major (its columns are the
  // box's axes in the world frame). Identity (the default: an axis-aligned box, a
  // table) takes the axis-aligned code path unchanged; a rotated box (a ramp, ch. 4's
  // cloth on a tilted surface) is solved in its own frame.
  std::array<float, 9> rot{1, 0, 0, 0, 1, 0, 0, 0, 1};
  float radius = 0;                    // sphere, capsule: radius (m)
  // Fraction of the tangential motion removed on contact, [0, 1]. Higher than the
  // floor's default: cloth draped on a shape should cling, not slide off.
  float friction = 0.9f;
  // Static friction (Coulomb's cone, position-based): a contact whose tangential motion
  // over the substep is at most static_friction times how far the surface pushed it
  // out keeps none of it (it stays put); otherwise `friction` applies as above. A
  // particle resting on a slope of angle a pushes in by g·cos a·h² and slides by
  // g·sin a·h², so it rests when tan a <= static_friction. 0 (the default, §2.4.3's
  // model): off, bit for bit. Kinetic-only friction lets a cloth creep down any slope.
  float static_friction = 0.0f;
  // Velocity of the collider, world frame, m/s: friction removes the tangential part
  // of the particle's motion relative to it (0 for scene shapes; a pusher's finger).
  std::array<float, 3> velocity{0, 0, 0};
};

Collider sphereCollider(const std::array<float, 3>& center, float radius_m);
// Axis-aligned box (a table is a box).
Collider boxCollider(const std::array<float, 3>& center, const std::array<float, 3>& half_m);
// A box turned by angle_rad about the unit axis through its centre (Rodrigues).
Collider rotatedBoxCollider(const std::array<float, 3>& center, const std::array<float, 3>& half_m,
                            const std::array<double, 3>& axis, double angle_rad);
Collider capsuleCollider(const std::array<float, 3>& a, const std::array<float, 3>& b,
                         float radius_m);
// A non-sticky finger whose fingertip disc (centre bottom_center, radius) presses down.
Collider pusherCollider(const std::array<float, 3>& bottom_center, float radius_m,
                        const std::array<float, 3>& velocity_m_s, float friction);

// Projects one point p that lies within `offset` of (or inside) the collider onto its
// surface inflated by offset. Returns true and sets p and the outward unit normal n
// if it projected; false if p is clear. Spheres and capsules push radially. A box
// pushes through the face of least penetration, unless `prev` (the point's position a
// step ago) is given and was outside: then through the face it came in by, so that
// constraints pulling a particle deep into a box (or a box standing on the floor)
// never push it out through the far side. A box whose inflated bottom reaches down to
// floor_z is never left through its bottom face (it stands on the floor); a sphere or
// capsule whose radial exit lies below floor_z is left straight up. A rotated box
// has no level bottom: every face is open (the floor, last, lifts what goes under).
bool projectOut(const Collider& c, float offset, std::array<float, 3>& p, std::array<float, 3>& n,
                const float* prev = nullptr, float floor_z = -INFINITY);

// Collide stage: every collider (its own friction), then the floor z = floor_z_m (if
// enabled; settings.friction). The floor goes last so that no shape pushes a particle
// below it; a particle the floor lifts (or its friction drags) into a shape is then
// pushed out of the shapes once more, without friction. Skips stuck particles and
// fixed ones.
void collideParticles(const ClothModel& model, ClothState& state,
                      const std::vector<Collider>& colliders, const StepSettings& settings);

}  // namespace sticky::cloth
