# Sliding a towel 0.2 m (thesis §3.6, the towel of fig. 3.7, over the slide distance of
# the slide task). The towel is 0.1 kg, held only by friction (docs/scenarios.md "The
# towel"): thumb and index press its near edge (4 cm in) to the table and drag it
# 0.2 m in a direction drawn from the seed, away from the robot (within 20 degrees of
# +x). It follows while the tips' friction on it (mu 1.2 times their pressing force)
# beats the table's (mu 0.5 times pressing force plus weight).
# IK: pre_wave (as pinch_drag_towel): the default IK holds the distal capsules off the
# table top, so through the 4 mm towel the fingertips barely press and it stays put.
# Issue 13 re-scripted it from five fingertips dragging towards the robot: with the
# towel by contact that direction ran the arm to its reach and stalled.
# Criteria: towel_follows = |centroid displacement - goal| / |goal| <= 0.25 (within
# 5 cm of the 0.2 m goal); squeezed_while_dragging = >= 1 particle in static friction
# with a fingertip throughout the drag; longest_stall_s <= 0.5 s; finite state.
# Seeds 0..19: 20/20.
name: teleop_slide_towel
app: teleop
description: Thumb and index press the towel's near edge to the table and drag it 0.2 m by friction.
random:
  a: [-20, 20]
time_limit: 7.0
ik: {pre_wave: true}
scene:
  robot: true
  table: true
  towel: {center: [0.90, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
  region: {center: [0.85, -0.33, 0.66], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [0.79, -0.30]}
  - down: {index: [0.79, -0.36]}
  - wait: 1.0
  - move: {to: {thumb: [0.79 + 0.2 * cos(deg($a)), -0.30 + 0.2 * sin(deg($a))],
                index: [0.79 + 0.2 * cos(deg($a)), -0.36 + 0.2 * sin(deg($a))]}, duration: 4.0}
  - up: [thumb, index]
  - wait: 1.0
success:
  - {name: towel_follows, measure: centroid_error, goal: [0.2 * cos(deg($a)), 0.2 * sin(deg($a))], max: 0.25}
  - {name: squeezed_while_dragging, measure: held_particles, during: [1.5, 5.2], min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -40}
