# Spongy-ball slide 0.2 m (thesis §3.6, the slide task) by the watching operator
# (issue 12), as slide_pill_bottle_watched.yaml: the ball is dragged along the table in
# a thumb-index pinch at its equator (grip: pinch). The operator scrolls the region
# over it, comes down in the air on either side, finds the height by tilt, closes 6 mm
# inside its 35 mm radius, drags it to the goal at 6 cm/s, opens each finger outward,
# tilts up and away, lets go and checks; a ball that leaves the grip (it rolls out of a
# drag along the pinch's axis) is let go and grasped again where it lies.
# A 12 mm squeeze (the pick-and-place's) passed 35 of 40 tuning seeds (6 mm: 39/40); on
# three of the failures the ball rose over 1 cm (seed 11's trace: it rose with a finger
# as the fingers opened and withdrew); a three-finger pinch squeezed it up or out of the
# hand (10/40).
# The ball's body origin is its centre (models/objects/spongy_ball.xml).
# Hidden conditions as for every slide (start +-2 cm; a goal 0.2 m away in any
# direction that keeps it on the reachable table; mass, friction and fingertip friction
# drawn; an errant touch on one seed in five), never told to the operator.
# Criteria: at_goal = the ball's xy distance from the goal at the end <= 3 cm;
# on_table = its centre within -1..+1 cm of its resting height all run (slid, not
# lifted or squashed); finished = the operator let go and was done in time;
# longest_stall_s <= 0.5; finite. Budget: the thesis's 20 s.
# This replaces a fixed four-finger cage on the pre-wave IK (stalled on 86% of its
# control steps; on the default IK it squeezed the ball off the table).
# Tuned on seeds 0..99; reported on seeds 100..199 in docs/scenarios.md.
name: teleop_slide_spongy_ball
app: teleop
description: A watching operator drags a spongy ball 0.2 m along the table in a thumb-index pinch.
time_limit: 20
hidden:
  object: spongy_ball
  start: [0.97, -0.29]
  goal_distance: 0.2
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: spongy_ball, pos: [$start_x, $start_y, 0.695], yaw_deg: $start_yaw_deg}
  region: {center: [0.92, -0.30, 0.78]}
task:
  kind: slide
  grip: pinch
  object: spongy_ball
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.035], index: [0, -0.035]}
  grasp_z: 0.035
  speed: 0.06
  squeeze: 0.006
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: spongy_ball, goal: [$goal_x, $goal_y], max: 0.03}
  - {name: on_table_low, measure: object_rise, object: spongy_ball, during: [0, 20], min: -0.01}
  - {name: on_table_high, measure: object_rise, object: spongy_ball, during: [0, 20], max: 0.01}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.93, -0.35, 0.70], distance: 0.9, azimuth: 160, elevation: -40}
