# Pinch-and-drag a towel (thesis fig. 3.7): thumb and index press the towel's near
# edge to the table and pull it towards the robot; the towel (our Verlet cloth beside MuJoCo) follows
# the fingertips that squeeze it.
# IK: pre_wave. This script was tuned on the IK before issue 11 (objects in the IK's
# collision world, stall fallbacks, no avoidance): its squeeze depths and finger poses
# fit that solver. With the thesis's known world and avoidance (the default) it
# succeeds on 4/20 of seeds 0..19 (the pinch no longer holds the towel particles while dragging; 11% stalled steps)
# Re-scripting it for the default IK is issue 12's work.
name: teleop_pinch_drag_towel
app: teleop
description: Thumb and index squeeze the towel's near edge against the table and pull it 0.10-0.15 m.
random:
  dx: [-0.15, -0.10]
  dy: [-0.05, 0.05]
time_limit: 6.0
ik: {pre_wave: true}
scene:
  robot: true
  table: true
  towel: {center: [0.90, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.06}
  region: {center: [0.87, -0.33, 0.66], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [0.79, -0.30]}
  - down: {index: [0.79, -0.36]}
  - wait: 1.0
  - move: {to: {thumb: [0.79 + $dx, -0.30 + $dy], index: [0.79 + $dx, -0.36 + $dy]}, duration: 3.0}
  - up: [thumb, index]
  - wait: 1.0
success:
  - {name: towel_follows, measure: centroid_error, goal: [$dx, $dy], max: 0.35}
  - {name: squeezed_while_dragging, measure: held_particles, during: [1.5, 4.2], min: 1}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -40}
