# Pill-bottle pick-and-place with a two-finger pinch (thesis fig. 3.11), done the
# thesis's way (issue 12): the control region is the pad's size (19.7 x 14.8 cm), so the
# 0.4 m carry edge-scrolls it (§3.5.3), and height comes from tilt (eq. 3.6-3.7).
# The watching operator (task:, src/scenario/watching_operator.h) sees the bottle and
# the fingertips at 10 Hz, 150 ms late. It scrolls the region over the bottle with one
# finger, puts thumb and index down on either side in the air, tilts down until the
# fingertips are 6.5 cm above the table (above the bottle's centre of mass, so the
# pinch does not swing it about the thumb-index axis), closes 12 mm inside the sides,
# tilts up until the bottle has risen 5 cm, carries it to the goal (edge scrolling past
# the pad's edge), tilts down until it stands, opens each finger outward, tilts up and
# away, lets go, and checks; a slip re-grasps 3 mm deeper, a miss starts again.
# Hidden conditions (never told to the operator): the start within +-2 cm and +-20 deg,
# a goal 0.4 m away in any direction that keeps it on the reachable table
# (x 0.75..1.10, y -0.75..-0.05), bottle mass x0.7..1.4 and friction x0.7..1.3,
# fingertip friction 0.8..1.2, and an errant touch on one seed in five.
# Criteria: at_goal = the bottle's xy distance from the goal at the end <= 4 cm;
# upright = its height within +-1 cm of where it started (standing, not lying or
# held); finished = the operator let go and was done in time; longest_stall_s <= 0.5;
# finite. The run ends 1 s after the operator is done,
# so sim_time_s is the task's time; the budget is the thesis's 40 s.
# Tuned on seeds 0..49 (49/50); reported on seeds 100..199 in docs/scenarios.md.
name: teleop_pick_place_pill_bottle
app: teleop
description: A watching operator pinches a pill bottle, lifts it by tilt, carries it 0.4 m with edge scrolling and sets it down.
time_limit: 40
hidden:
  object: pill_bottle
  start: [0.93, -0.29]
  goal_distance: 0.4
  goal_heading_deg: [-180, 180]
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: pill_bottle, pos: [$start_x, $start_y, 0.66], yaw_deg: $start_yaw_deg}
  region: {center: [0.92, -0.30, 0.78]}
task:
  kind: pick_place
  object: pill_bottle
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.028], index: [0, -0.028]}
  grasp_z: 0.065
  squeeze: 0.012
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: pill_bottle, goal: [$goal_x, $goal_y], max: 0.04}
  - {name: upright_low, measure: object_rise, object: pill_bottle, min: -0.01}
  - {name: upright_high, measure: object_rise, object: pill_bottle, max: 0.01}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.93, -0.40, 0.70], distance: 1.1, azimuth: 160, elevation: -40}
