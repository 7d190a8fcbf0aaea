# Cup pick-and-place over 0.4 m (thesis §3.6), done the thesis's way (issue 12): the
# control region is the pad's size (19.7 x 14.8 cm), so the carry edge-scrolls it
# (§3.5.3), and height comes from tilt (eq. 3.6-3.7). The four-finger power grasp of
# fig. 3.12 stays in cup_power_grasp.yaml; this file replaces the fixed script it had
# before (a rim grasp on a wide region, tuned on the exact start: 19/20 of 0..19).
# The watching operator (task:, src/scenario/watching_operator.h) sees the cup and the
# fingertips at 10 Hz, 150 ms late. It scrolls the region over the cup with one finger,
# puts thumb and index down on either side in the air (2 cm outside the wall), tilts
# down until the fingertips are 7 cm above the table (2.4 cm below the rim, above the
# cup's centre of mass), closes 12 mm inside the wall, tilts up until the cup has risen
# 5 cm, carries it to the goal (edge scrolling past the pad's edge), tilts down until it
# stands, opens each finger outward, tilts up and away, lets go, and checks; a slip
# re-grasps 3 mm deeper, a miss starts again.
# Why this start (0.93, -0.20): the pill bottle's start (0.93, -0.29) puts the cup's
# wall round the fingertips of the robot's start pose (they rest at x 0.87-0.90, 2.6 cm
# above the table, y -0.28..-0.38): the fingers start inside the hollow cup and lift or
# knock it as the hand first moves (there, 20/40 of seeds 0..39 passed, and all 13
# failures of a five-finger grasp began in the first 0.6 s).
# The goal's reach box keeps the cup's wall 3 cm inside the table's edge, as the pill
# bottle's keeps its wall (x 0.75..1.07, y -0.73..-0.05; the table top ends at x 1.15
# and y -0.80): with the bottle's box, 4 of the 5 goals beyond x 1.09 on seeds 0..99
# (five-finger grasp) ended with the cup knocked off the table as the hand withdrew.
# Grasps tried from this start, seeds 0..99: thumb and index 99/100 (this file), four
# fingers 95/100, five fingers 96/100 (that one, reported first, also passed 98/100
# of 100..199).
# Hidden conditions (never told to the operator): the start within +-2 cm (the cup is
# round: its heading does nothing), a goal 0.4 m away in any direction that keeps it in
# that box, cup mass x0.7..1.4 and friction x0.7..1.3, fingertip friction 0.8..1.2, and
# an errant touch on one seed in five.
# Criteria: at_goal = the cup's xy distance from the goal at the end <= 4 cm; upright =
# its height within +-1 cm of where it started (standing, not lying or held);
# finished = the operator let go and was done in time; longest_stall_s <= 0.5;
# finite. The budget is the thesis's 40 s.
# Tuned on seeds 0..99: 99/100 (seed 5, an errant-touch seed: the cup drops out of the
# pinch 0.2 m into the carry, lands leaning, and three re-grasps do not lift it);
# seeds 100..199: 100/100 (docs/scenarios.md).
name: teleop_pick_place_cup
app: teleop
description: A watching operator pinches a cup, lifts it by tilt, carries it 0.4 m with edge scrolling and sets it down.
time_limit: 40
hidden:
  object: cup
  start: [0.93, -0.20]
  goal_distance: 0.4
  goal_heading_deg: [-180, 180]
  reach: {x: [0.75, 1.07], y: [-0.73, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: cup, pos: [$start_x, $start_y, 0.66]}
  region: {center: [0.92, -0.30, 0.78]}
task:
  kind: pick_place
  object: cup
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.04], index: [0, -0.04]}
  grasp_z: 0.07
  squeeze: 0.012
  open: 0.02
success:
  - {name: at_goal, measure: object_goal_distance, object: cup, goal: [$goal_x, $goal_y], max: 0.04}
  - {name: upright_low, measure: object_rise, object: cup, min: -0.01}
  - {name: upright_high, measure: object_rise, object: cup, max: 0.01}
  - {name: finished, measure: operator_done, min: 1}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.93, -0.40, 0.70], distance: 1.1, azimuth: 160, elevation: -40}
