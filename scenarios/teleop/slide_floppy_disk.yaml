# Floppy-disk slide 0.2 m (thesis §3.6, the slide task) by the watching operator
# (issue 12), the way the thesis's successful testers slid the disk (fig. 3.8: "landing
# a number of fingers on the disk surface, in an attempt to pin the disk down before
# moving it", with "two or more pinning fingers near the center of the disk"): all five
# fingertips come down in the air over the disk (grip: pin), the operator tilts down
# until they press on its top (fingertip sites 3 mm above the table, the disk's top at
# 3.3 mm), drags it to the goal at 5 cm/s by fingertip friction, tilts up and away, lets
# go and checks; a disk that leaves the fingers is let go and pinned again where it lies.
# All five are active, so no finger hangs in the rest posture to strike the disk.
# Hidden conditions as for every slide (start +-2 cm, heading +-20 degrees; a goal 0.2 m
# away in any direction that keeps it on the reachable table; mass, friction and
# fingertip friction drawn; an errant touch on one seed in five), never told to the
# operator.
# Criteria: at_goal = the disk centre's xy distance from the goal at the end <= 3.5 cm;
# flat = it stays on the table all run (object_rise within +-5 mm: not flipped up onto
# a fingertip); finished = the operator let go and was done in time; longest_stall_s
# <= 0.5; finite. Budget: the thesis's 20 s.
# With the fingertip sites 5 mm up, one of ten tuning seeds ran out of time 8.5 cm short
# of the goal; at the table top (0), 4 of 10 failed on stalls (seed 4's trace: the hand
# pressed so low that the thumb's middle link and the forearm met the table as it withdrew).
# This replaces a fixed gathering push on a wide region and the pre-wave IK (on the
# default IK it reached 11/20 of seeds 0..19).
# Tuned on seeds 0..99 (100/100); reported on seeds 100..199 in docs/scenarios.md.
name: teleop_slide_floppy_disk
app: teleop
description: A watching operator pins a floppy disk with five fingertips and drags it 0.2 m along the table.
time_limit: 20
hidden:
  object: floppy_disk
  start: [0.97, -0.32]
  goal_distance: 0.2
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: floppy_disk, pos: [$start_x, $start_y, 0.66], yaw_deg: $start_yaw_deg}
  region: {center: [0.95, -0.31, 0.78]}
task:
  kind: slide
  grip: pin
  object: floppy_disk
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [-0.02, 0.035], index: [0.01, 0.018], middle: [0.015, 0.0], ring: [0.01, -0.018], little: [0.0, -0.035]}
  grasp_z: 0.003
  speed: 0.05
success:
  - {name: at_goal, measure: object_goal_distance, object: floppy_disk, goal: [$goal_x, $goal_y], max: 0.035}
  - {name: flat_low, measure: object_rise, object: floppy_disk, during: [0, 20], min: -0.005}
  - {name: flat_high, measure: object_rise, object: floppy_disk, during: [0, 20], max: 0.005}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.35, 0.70], distance: 0.9, azimuth: 160, elevation: -40}
