# Screwdriver slide 0.2 m (thesis §3.6, the slide task: "testers were very successful
# with the screwdriver ... a pinch gesture involving at least 2 fingers") by the watching
# operator (issue 12), with hidden conditions. The screwdriver lies across the hand's path
# (along y, shaft to +y, heading 70..110 degrees). All five fingers come down around it,
# in its own frame (fingers_frame: object) about its centre of mass (grasp_center: 2.86
# cm from the handle's centre towards the shaft): the thumb behind the hexagonal handle,
# index and middle in front, ring and little beyond the middle, active only so they do
# not hang in the rest posture over the handle. The operator finds the height by tilt
# (fingertip sites 6 mm above the table: the thumb's axis and the index's tip meet the
# handle near its axis, so the pinch neither rides over it nor wedges it up), closes
# 1 cm, drags at 7 cm/s, opens, tilts up and away and lets go; a handle that leaves the
# grip (it rolls and slides in the pinch when dragged toward the thumb or along its
# axis) is let go and grasped again where it lies.
# Hidden conditions as for every slide (start +-2 cm, heading +-20 degrees; a goal 0.2 m
# away in any direction that keeps it on the reachable table; mass, friction and
# fingertip friction drawn; an errant touch on one seed in five), never told to the
# operator. The nominal start is 12 cm farther from the robot than the fixed script's
# was: nearer, the thumb sweeps the handle as it rises to the region.
# Criteria: at_goal = the handle centre's xy distance from the goal at the end <= 3.5 cm;
# on_table = its centre of mass never rises more than 1 cm (dragged, not lifted; the
# origin on its footprint would rise 6.5 mm for every flat the handle rolls);
# longest_stall_s <= 0.5; finite. Budget: the thesis's 20 s.
# This replaces a fixed script on a wide region (20/20 on seeds 0..19, start and
# direction drawn in narrow ranges, no hidden conditions).
# Tuned on seeds 0..99 (86/100); reported on seeds 100..199 in docs/scenarios.md. Most
# failures run out of the 20 s after the handle leaves the grip once.
name: teleop_slide_screwdriver
app: teleop
description: A watching operator pinches a screwdriver at its centre of mass and drags it 0.2 m along the table.
time_limit: 20
hidden:
  object: screwdriver
  start: [0.99, -0.32]
  start_yaw_deg: 90
  goal_distance: 0.2
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: screwdriver, pos: [$start_x, $start_y, 0.66], yaw_deg: $start_yaw_deg}
  region: {center: [0.97, -0.30, 0.78]}
task:
  kind: slide
  grip: pinch
  object: screwdriver
  goal: [$goal_x, $goal_y]
  fingers_frame: object
  grasp_center: [0.0286, 0]
  fingers: {thumb: [0, 0.038], index: [0, -0.023], middle: [-0.022, -0.023], ring: [-0.044, -0.035], little: [-0.066, -0.035]}
  grasp_z: 0.006
  speed: 0.07
  squeeze: 0.01
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: screwdriver, goal: [$goal_x, $goal_y], max: 0.035}
  - {name: on_table, measure: object_com_rise, object: screwdriver, during: [0, 20], max: 0.01}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.35, 0.70], distance: 0.9, azimuth: 160, elevation: -40}
