# Pinch-and-drag a towel (thesis fig. 3.7): thumb and index press the towel's near
# edge to the table and pull it towards the robot. The towel (0.1 kg, our Verlet cloth
# in frictional contact with MuJoCo both ways, docs/scenarios.md "The towel") follows
# only as far as the tips' friction on it beats the table's.
# IK: pre_wave. This script was tuned on the IK before issue 11 (objects in the IK's
# collision world, stall fallbacks, no avoidance): its finger poses fit that solver,
# and with the default IK the distal capsules are held off the table top, so through
# the 4 mm towel the fingertips barely press.
# Criteria: towel_follows = |centroid displacement - goal| / |goal| <= 0.35;
# squeezed_while_dragging = >= 1 particle in static friction with a fingertip
# throughout the drag; longest_stall_s <= 1.0 s; finite state.
# Seeds 0..19: 20/20 (issue 13, towel by contact).
name: teleop_pinch_drag_towel
app: teleop
description: Thumb and index press the towel's near edge to the table and pull it 0.10-0.15 m by friction.
random:
  dx: [-0.15, -0.10]
  dy: [-0.05, 0.05]
time_limit: 6.0
ik: {pre_wave: true}
scene:
  robot: true
  table: true
  towel: {center: [0.90, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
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
