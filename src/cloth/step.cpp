#include "cloth/step.h"

#include <algorithm>
#include <cmath>

#include "cloth/anchor_tethers.h"
#include "cloth/anchors.h"
#include "cloth/colliders.h"
#include "cloth/constraints.h"
#include "cloth/hold_patch.h"
#include "cloth/integrate.h"
#include "cloth/repulsion.h"
#include "cloth/stretch_hierarchy.h"
#include "cloth/stretch_limit.h"
#include "cloth/tear.h"

namespace sticky::cloth {

void substepPlan(const StepSettings& s, double dt_s, int& n, double& h_s) {
  n = std::max(1, s.substeps);
  const int cap = std::max(n, s.max_substeps);
  h_s = dt_s / n;
  if (s.max_substep_dt_s > 0 && h_s > s.max_substep_dt_s) {
    n = std::min(cap, static_cast<int>(std::ceil(dt_s / s.max_substep_dt_s - 1e-9)));
    h_s = std::min(dt_s / n, s.max_substep_dt_s);  // beyond the cap, time is dropped
  }
}

StepReport stepWorld(ClothWorld& world, const StepSettings& settings, double dt_s) {
  StepReport report;
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return report;
  const ClothModel& model = world.model;
  ClothState& state = world.state;
  int n = 1;
  double h = dt_s;
  substepPlan(settings, dt_s, n, h);
  const int iterations = std::clamp(settings.iterations, 0, 1000);
  const float relaxation = std::clamp(settings.relaxation, 0.0f, 1.99f);
  // A world grown by other means than addGridCloth: plan its batches (allocates once).
  if (!projectionPlanCurrent(model, world.projection)) buildProjectionPlan(model, world.projection);
  if (settings.anchor_tethers) updateAnchorTethers(model, state, world.anchors, world.anchor_tethers);
  // The hierarchical strain limit's coarse levels: built the first frame it is on (and
  // for cloths added since), never while it is off.
  if (settings.stretch_limit > 0 && settings.stretch_limit_levels > 0) ensureStretchHierarchy(world);
  const bool hold_patch = settings.stretch_limit > 0 && settings.stretch_limit_hold_radius_m > 0;
  if (hold_patch) updateHoldPatch(model, world.anchors, settings.stretch_limit_hold_radius_m, world.hold_patch);
  for (int sub = 0; sub < n; ++sub) {
    // 1. integrate
    integrateVerlet(model, state, settings.gravity, settings.air_drag, h);
    // 2. sticky fingers and pins
    applyAnchors(model, state, world.anchors, static_cast<float>(sub) / static_cast<float>(n),
                 static_cast<float>(sub + 1) / static_cast<float>(n));
    // 3. constraints; with repulsion, each pass is followed by one of repulsion and
    //    one of the shapes (stage 4), so that neither the constraints nor the floor
    //    can carry a particle through another between two checks
    const bool repel = settings.repulsion_m > 0;
    if (!repel) {
      solveConstraints(model, state, iterations, relaxation, settings.simd_width, &world.projection);
    } else {
      findRepulsionPairs(model, state, settings.repulsion_m, world.repulsion);
      for (int it = 0; it < std::max(1, iterations); ++it) {
        if (it < iterations) solveConstraints(model, state, 1, relaxation, settings.simd_width, &world.projection);
        report.repelled +=
            projectRepulsionPairs(state, settings.repulsion_m, settings.repulsion_friction, world.repulsion);
        collideParticles(model, state, world.colliders, settings);
      }
    }
    if (settings.tethers) applyTethers(model, state);
    if (settings.anchor_tethers) applyAnchorTethers(model, state, world.anchor_tethers);
    for (int sweep = 0; settings.stretch_limit > 0 && sweep < std::clamp(settings.stretch_limit_sweeps, 1, 100);
         ++sweep) {
      limitStretchCoarse(model, state, world.stretch_hierarchy, settings.stretch_limit,
                         std::clamp(settings.stretch_limit_levels, 0, 64),
                         std::clamp(settings.stretch_limit_coarse_passes, 0, 1000),
                         std::clamp(settings.stretch_limit_coarse_scale, 0.0f, 1.0f),
                         std::clamp(settings.stretch_limit_smooth_levels, 0, 64));
      limitStretch(model, state, world.projection, settings.stretch_limit,
                   std::clamp(settings.stretch_limit_passes, 0, 1000), settings.simd_width);
    }
    if (hold_patch)
      limitHoldPatch(model, state, world.hold_patch, settings.stretch_limit,
                     std::clamp(settings.stretch_limit_hold_passes, 0, 1000));
    // 4. collide: with repulsion, particle pairs, then the scene's shapes, once more
    //    after the tethers and limits
    if (repel)
      report.repelled += projectRepulsionPairs(state, settings.repulsion_m, settings.repulsion_friction, world.repulsion);
    collideParticles(model, state, world.colliders, settings);
  }
  report.substeps = n;
  report.dt_used_s = h * n;
  // 5. tear
  const bool fingers_moved = maxFingerMotion(world.anchors) > 0;
  if (settings.tearing && (!settings.tear_only_while_fingers_move || fingers_moved))
    report.torn = tearOverstretched(model, state, settings.max_tears_per_frame, world.tear_scratch);
  finishAnchorFrame(world.anchors);
  state.frame += 1;
  return report;
}

}  // namespace sticky::cloth
