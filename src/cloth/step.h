// The frame step of a cloth world: one function, named stages, in order.
#pragma once

#include "cloth/cloth_world.h"
#include "cloth/step_settings.h"

namespace sticky::cloth {

struct StepReport {
  int substeps = 0;         // substeps taken
  double dt_used_s = 0;     // simulated time (frame time minus any dropped spike)
  int torn = 0;             // constraints removed by tearing this frame
  int repelled = 0;         // particle pairs pushed apart by repulsion, summed over substeps
};

// Steps the world by dt_s (normally settings.frame_dt_s). Per substep h:
//   1. integrate  (eq. 2.1-2.2, gravity, air drag)
//   2. sticky/pins (stuck particles follow their anchors, interpolated over the frame)
//   3. constraints (settings.iterations passes of eq. 2.3-2.6; then tethers and the
//                   strain limit (plain or hierarchical) if enabled;
//                   with repulsion, each pass followed by a repulsion pass and stage 4)
//   4. collide     (particle pairs if settings.repulsion_m > 0; then floor and
//                   colliders, surface offset, friction)
// and once per frame, after the last substep:
//   5. tear        (§2.3.5, capped, only while fingers move if so set)
// dt_s <= 0 or non-finite steps nothing (anchors keep their pending motion).
// Allocates nothing (with repulsion on: only in a frame after the particle count changed;
// with stretch_limit_levels > 0: in the first such frame and the first after a cloth is
// added, unless ensureStretchHierarchy was called).
StepReport stepWorld(ClothWorld& world, const StepSettings& settings, double dt_s);

// Number of substeps and their length for a frame of dt_s (the spike rule).
void substepPlan(const StepSettings& settings, double dt_s, int& n, double& h_s);

}  // namespace sticky::cloth
