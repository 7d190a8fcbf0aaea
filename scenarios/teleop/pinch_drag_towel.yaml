# Dragging a towel towards the robot (thesis fig. 3.7, "pinching and dragging a towel
# using a simple pinch-and-slide gesture") on the default IK: all five fingertips land
# on the towel's near edge (4-7.5 cm in), press it to the table and pull it 0.10-0.15
# m towards the robot (and up to 5 cm sideways, drawn from the seed); the device tilts
# up (18 degrees for 0.8 s, ~2 cm) before the fingers let go. The control region is
# the pad's size (§3.5.3): the fingers slide 3 s to the hold line by the pad's near
# edge, rest there while the region scrolls the rest of the way at 0.1 m/s (the drag
# ends at 4.9-5.4 s on seeds 0..9 and 86, 168), then tilt up. The towel (0.1 kg, our
# Verlet cloth in frictional contact with MuJoCo both ways, docs/scenarios.md "The
# towel") follows only as far as the tips' friction on it beats the table's.
# Not a two-finger pinch, though the thesis's testers pinched: on the default IK thumb
# and index do not carry the towel (seeds 0..19, wide region: pressing at the
# fingertip sites 3 mm up, 0/20, towel_follows median 0.93; closing from 6 to 2 cm
# apart there before the drag, 0/20; the pre-wave script's press on the table top,
# 18/100 of seeds 0..99 under the 1.0 s stall limit it had). Why five tips 3 mm up
# (region z 0.663) is in slide_towel.yaml: on the table top the capsules rest on the
# table between the towel's particles and MuJoCo's tip-table friction holds them back.
# Height window (seeds 0..19, this file): region z 0.662 19/20 (a stall), 0.6625 to
# 0.6635 20/20, 0.664 19/20 (towel_follows 0.35).
# Criteria: towel_follows = |centroid displacement - goal| / |goal| <= 0.35;
# squeezed_while_dragging = >= 1 particle in static friction with a fingertip
# throughout the drag (1.5-5.0 s: on the shortest drags it takes in the first 0.1 s of
# the tilt); longest_stall_s <= 0.5 s (the project default; 1.0 s on the pre-wave IK);
# finite state. Time limit 8 s (the hand lets go at 5.8-6.2 s).
# Tuned on seeds 0..99: 100/100 (towel_follows 0.01-0.08); seeds 100..199: 100/100
# (0.01-0.09), no stalled control step on any of the 200. On the wide region this file
# had before (half 0.26 x 0.195, no scrolling): 100/100 on both.
name: teleop_pinch_drag_towel
app: teleop
description: Five fingertips press the towel's near edge to the table and pull it 0.10-0.15 m towards the robot by friction.
random:
  dx: [-0.15, -0.10]
  dy: [-0.05, 0.05]
time_limit: 8.0
scene:
  robot: true
  table: true
  towel: {center: [0.90, -0.33], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
  region: {center: [0.87, -0.33, 0.663]}
operator:
  - down: {thumb: [0.79, -0.295]}
  - down: {index: [0.82, -0.312]}
  - down: {middle: [0.825, -0.33]}
  - down: {ring: [0.82, -0.348]}
  - down: {little: [0.81, -0.365]}
  - wait: 1.0
  - move:
      to: {thumb: [0.79 + $dx, -0.295 + $dy], index: [0.82 + $dx, -0.312 + $dy],
           middle: [0.825 + $dx, -0.33 + $dy], ring: [0.82 + $dx, -0.348 + $dy],
           little: [0.81 + $dx, -0.365 + $dy]}
      duration: 3.0
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 0.4
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: towel_follows, measure: centroid_error, goal: [$dx, $dy], max: 0.35}
  - {name: squeezed_while_dragging, measure: held_particles, during: [1.5, 5.0], min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -40}
