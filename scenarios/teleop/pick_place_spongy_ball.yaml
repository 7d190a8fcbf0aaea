# Spongy-ball pick-and-place over 0.4 m (thesis §3.6) by the watching operator
# (issue 12), as pick_place_pill_bottle.yaml: the control region is the pad's size
# (19.7 x 14.8 cm), so the carry edge-scrolls it (§3.5.3), and height comes from tilt
# (eq. 3.6-3.7). The operator (task:, src/scenario/watching_operator.h) sees the ball
# and the fingertips at 10 Hz, 150 ms late. It scrolls the region over the ball, puts
# thumb and index down on either side in the air, tilts down until the fingertips are
# at the ball's equator (3.5 cm up), closes 12 mm inside its 35 mm radius, tilts up
# until the ball has risen 5 cm, carries it to the goal, tilts down until it rests,
# opens each finger outward, tilts up and away, lets go, and checks; a slip re-grasps
# 3 mm deeper, a dropped ball is grasped again where it lies.
# The ball's body origin is its centre (models/objects/spongy_ball.xml), so rises and
# goal distances do not swing as it rolls. Its nominal start is 4 cm farther from the
# robot than the pill bottle's: nearer, the hand's start pose touches it.
# Hidden conditions (never told to the operator): the start within +-2 cm, a goal
# 0.4 m away in any direction that keeps it on the reachable table (x 0.75..1.10,
# y -0.75..-0.05), ball mass x0.7..1.4 and friction x0.7..1.3, fingertip friction
# 0.8..1.2, and an errant touch on one seed in five.
# Criteria: at_goal = the ball's xy distance from the goal at the end <= 4 cm;
# on_table = its centre within +-1 cm of its resting height at the end (resting, not
# held or squashed); finished = the operator let go and was done in time;
# longest_stall_s <= 0.5; finite. The run ends 1 s after the
# operator is done, so sim_time_s is the task's time; the budget is the thesis's 40 s.
# This replaces a fixed four-finger script on the pre-wave IK (stalled on 92% of its
# control steps; on the default IK it squeezed the ball up out of the hand).
# Tuned on seeds 0..99; reported on seeds 100..199 in docs/scenarios.md.
name: teleop_pick_place_spongy_ball
app: teleop
description: A watching operator pinches a spongy ball, lifts it by tilt, carries it 0.4 m with edge scrolling and sets it down.
time_limit: 40
hidden:
  object: spongy_ball
  start: [0.97, -0.29]
  goal_distance: 0.4
  goal_heading_deg: [-180, 180]
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: spongy_ball, pos: [$start_x, $start_y, 0.695], yaw_deg: $start_yaw_deg}
  region: {center: [0.92, -0.30, 0.78]}
task:
  kind: pick_place
  object: spongy_ball
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.035], index: [0, -0.035]}
  grasp_z: 0.035
  squeeze: 0.012
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: spongy_ball, goal: [$goal_x, $goal_y], max: 0.04}
  - {name: on_table_low, measure: object_rise, object: spongy_ball, min: -0.01}
  - {name: on_table_high, measure: object_rise, object: spongy_ball, max: 0.01}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.93, -0.40, 0.70], distance: 1.1, azimuth: 160, elevation: -40}
