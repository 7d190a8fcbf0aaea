# Pill-bottle slide 0.2 m by the watching operator (issue 12; the fixed-script slide is
# slide_pill_bottle.yaml, on a wide region and the pre-wave IK). The bottle is dragged
# upright along the table in a thumb-index pinch 2 cm above it (grip: pinch): the
# operator scrolls the region over it, comes down in the air on either side, finds the
# height by tilt, closes, drags it to the goal at 3.5 cm/s, opens each finger outward,
# tilts up and away, lets go and checks; the pushing slide (grip: push, fingers behind
# the object) failed on every tuning seed tried (the fingertips ride up onto the bottle
# and the curled rest fingers strike it), so this slide drags.
# Hidden conditions as for every slide (start +-2 cm, +-20 deg; a goal 0.2 m away in any
# direction that keeps it on the reachable table; mass, friction and fingertip friction
# drawn; an errant touch on one seed in five), never told to the operator.
# Criteria: at_goal = the bottle's xy distance from the goal at the end <= 3.5 cm;
# upright and on_table = its height within -1..+1 cm of where it started all run (it
# stays on the table, standing: a dragged bottle that tips raises its base's centre);
# finished = the operator let go and was done in time; longest_stall_s <= 0.5; finite.
# Budget: the thesis's 20 s.
# Tuned on seeds 0..59: 39/60 (0..99 on the final code: 63/100); reported on seeds
# 100..199 in docs/scenarios.md (64/100). Of those 36 failures, 15 tip as the hand
# comes down (the palm comes down over the cap), 13 in the drag (the base catches on
# the table), 8 as the fingers open or the hand withdraws. Not yet at issue 12's 90%.
name: teleop_slide_pill_bottle_watched
app: teleop
description: A watching operator drags a pill bottle 0.2 m along the table in a thumb-index pinch.
time_limit: 20
hidden:
  object: pill_bottle
  start: [0.93, -0.29]
  goal_distance: 0.2
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: pill_bottle, pos: [$start_x, $start_y, 0.66], yaw_deg: $start_yaw_deg}
  region: {center: [0.92, -0.30, 0.78]}
task:
  kind: slide
  grip: pinch
  object: pill_bottle
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.028], index: [0, -0.028]}
  grasp_z: 0.02
  speed: 0.035
  squeeze: 0.012
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: pill_bottle, goal: [$goal_x, $goal_y], max: 0.035}
  - {name: upright, measure: object_rise, object: pill_bottle, during: [0, 20], min: -0.01}
  - {name: on_table, measure: object_rise, object: pill_bottle, during: [0, 20], max: 0.01}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.93, -0.35, 0.70], distance: 0.9, azimuth: 160, elevation: -40}
