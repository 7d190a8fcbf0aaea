# Sliding a towel 0.2 m (thesis §3.6, the towel of fig. 3.7, over the slide distance
# of the slide task) on the default IK. The towel is 0.1 kg, held only by friction
# (docs/scenarios.md "The towel"): all five fingertips land on its near edge (4-7.5 cm
# in), press it to the table and drag it 0.2 m in a direction drawn from the seed,
# away from the robot (within 20 degrees of +x); the device tilts up (18 degrees for
# 0.8 s, the hand rises ~2 cm) before the fingers let go. The control region is the
# pad's size (§3.5.3): the fingers slide 4 s to the hold line by the pad's far edge,
# rest there while the region scrolls the rest of the way at 0.1 m/s (the drag ends at
# 6.2-6.3 s, seeds 0..9 and 86, 168), then tilt up. The towel follows while the tips'
# friction on it (mu 1.2 times their pressing force) beats the table's (mu 0.5 times
# pressing force plus weight).
# Why 3 mm (region z 0.663: the fingertip sites 3 mm above the table top, as the
# floppy disk's grasp_z): the IK holds each distal capsule on or above the table top.
# With the targets on the top (z 0.66) the capsules rest on the table between the
# towel's particles (13 mm apart), MuJoCo's tip-table contact carries their force (up
# to 23 N with five tips) and its friction holds them back, and the towel is dragged
# only by the capsules' sides (about 0.1 N a tip): thumb and index so passed 1/100 of
# seeds 0..99, five tips (no tilt) 1/20 of 0..19 (both on the wide region). At 3 mm
# the capsules' lowest points lie 0-2 mm up, in the 4 mm towel, touching only it. The
# window is narrow (seeds 0..19, this file): region z 0.662 0/20 (towel_follows
# 0.25-0.46; on seed 0 the towel's contacts with the table fall from 490 to 284 by 3.5
# s (particles leaving the table), where at 0.663 they stay near 440: read as the
# towel rucking up under the fingers' push rather than sliding; the pinch-drag, which
# pulls it, holds 19/20 at 0.662), 0.6625 15/20 (0.25-0.26), 0.663 and 0.6635 20/20,
# 0.664 2/20 (towel_follows 0.28-0.40; 9 lose the towel at some moment: squeezed 0).
# Two tips at 3 mm leave the towel behind (thumb and index, no tilt, wide region: 0/20
# of 0..19, towel_follows median 0.78): five carry it. Touching down farther in does
# not widen it: 3 cm farther, 16/20 at 0.663 and 15/20 at 0.662; 6 cm, 0/20 and 12/20.
# The tilt before letting go: at z 0.6625 without it, the released thumb going to its
# rest posture met the table with its middle link (seed 1, wide region, a 1.96 s stall
# to the end). Issue 13 re-scripted it from five fingertips dragging towards the
# robot: with the towel by contact that direction ran the arm to its reach and
# stalled.
# Criteria: towel_follows = |centroid displacement - goal| / |goal| <= 0.25 (within 5
# cm of the 0.2 m goal); squeezed_while_dragging = >= 1 particle in static friction
# with a fingertip throughout the drag (1.5-6.0 s); longest_stall_s <= 0.5 s; finite
# state. Time limit 9 s (the hand lets go at about 7.2 s).
# Tuned on seeds 0..99: 100/100; seeds 100..199: 99/100 (seed 168, a drag at +18.6
# degrees: towel_follows 0.28); no stalled control step on any of the 200. The worst
# are drags at +16.5 to +19.9 degrees (towel_follows 0.19-0.24 on 13 other seeds). On
# the wide region this file had before (half 0.26 x 0.195, no scrolling) it was
# 100/100 on both, worst seed 168 at 0.21: there its tips keep 10-13 particles in
# static friction, but from 3.5 s the towel's centroid moves 1.2 cm per 0.5 s against
# the fingers' 2.4 (the towel deforms about the grip).
name: teleop_slide_towel
app: teleop
description: Five fingertips press the towel's near edge to the table and drag it 0.2 m by friction.
random:
  a: [-20, 20]
time_limit: 9.0
scene:
  robot: true
  table: true
  towel: {center: [0.90, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
  region: {center: [0.85, -0.33, 0.663]}
operator:
  - down: {thumb: [0.79, -0.295]}
  - down: {index: [0.82, -0.312]}
  - down: {middle: [0.825, -0.33]}
  - down: {ring: [0.82, -0.348]}
  - down: {little: [0.81, -0.365]}
  - wait: 1.0
  - move:
      to: {thumb: [0.79 + 0.2 * cos(deg($a)), -0.295 + 0.2 * sin(deg($a))],
           index: [0.82 + 0.2 * cos(deg($a)), -0.312 + 0.2 * sin(deg($a))],
           middle: [0.825 + 0.2 * cos(deg($a)), -0.33 + 0.2 * sin(deg($a))],
           ring: [0.82 + 0.2 * cos(deg($a)), -0.348 + 0.2 * sin(deg($a))],
           little: [0.81 + 0.2 * cos(deg($a)), -0.365 + 0.2 * sin(deg($a))]}
      duration: 4.0
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 0.4
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: towel_follows, measure: centroid_error, goal: [0.2 * cos(deg($a)), 0.2 * sin(deg($a))], max: 0.25}
  - {name: squeezed_while_dragging, measure: held_particles, during: [1.5, 6.0], min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -40}
