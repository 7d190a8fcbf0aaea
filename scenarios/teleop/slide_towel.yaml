# Sliding a towel 0.2 m (thesis §3.6, the towel of fig. 3.7, over the slide distance of
# the slide task): all five fingertips squeeze the towel's near edge against the table
# (the sticky squeeze of docs/scenarios.md "The towel") and drag it 0.2 m in a
# direction drawn from the seed (towards the robot, within 20 degrees of -x).
# Criteria: towel_follows = |centroid displacement - goal| / |goal| <= 0.25 (within
# 5 cm of the 0.2 m goal); squeezed_while_dragging = the fingertips hold >= 1 particle
# throughout the drag; longest_stall_s <= 0.5 s; finite state.
name: teleop_slide_towel
app: teleop
description: Five fingertips squeeze the towel's near edge and drag it 0.2 m.
random:
  a: [160, 200]
time_limit: 7.0
scene:
  robot: true
  table: true
  towel: {center: [1.0, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.06}
  region: {center: [0.85, -0.33, 0.66], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [0.905, -0.27]}
  - down: {index: [0.91, -0.30]}
  - down: {middle: [0.91, -0.325]}
  - down: {ring: [0.91, -0.35]}
  - down: {little: [0.905, -0.375]}
  - wait: 1.0
  - move: {to: {thumb: [0.905 + 0.2 * cos(deg($a)), -0.27 + 0.2 * sin(deg($a))],
                index: [0.91 + 0.2 * cos(deg($a)), -0.30 + 0.2 * sin(deg($a))],
                middle: [0.91 + 0.2 * cos(deg($a)), -0.325 + 0.2 * sin(deg($a))],
                ring: [0.91 + 0.2 * cos(deg($a)), -0.35 + 0.2 * sin(deg($a))],
                little: [0.905 + 0.2 * cos(deg($a)), -0.375 + 0.2 * sin(deg($a))]}, duration: 4.0}
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: towel_follows, measure: centroid_error, goal: [0.2 * cos(deg($a)), 0.2 * sin(deg($a))], max: 0.25}
  - {name: squeezed_while_dragging, measure: held_particles, during: [1.5, 5.2], min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.82, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -40}
