# Pill-bottle pick-and-place with a two-finger pinch (thesis fig. 3.11). Thumb and
# index touch down behind the upright bottle, close on its sides at mid-height
# (region z 0.695; the targets lie 9 mm inside the 20 mm radius, so the position-
# controlled fingertips squeeze), the device tilts up 18 degrees (the region and the
# pinch rise ~6 cm), the pinch carries the bottle ~0.3 m to a goal drawn from the seed,
# the device tilts down to set it on the table, and the fingers lift off (release).
# Criteria: carried = bottle height gain, worst over the carry (3.6-6.6 s), >= 2 cm (the lift is ~6 cm; the pinch can slip ~3 cm);
# at_goal = bottle's xy distance from the goal at the end <= 0.04 m; upright = its
# height gain at the end within +-1 cm (set down standing, not lying or held);
# longest_stall_s <= 0.5 s; finite state. The bottle is not in the IK's collision world
# (issue 11: only the robot, table and floor are), so the pinch that squeezes it onto
# the index's middle phalanx no longer stalls the IK: 0% stalled steps over seeds 0..19
# (70% before), 20/20 seeds (19/20 before).
name: teleop_pick_place_pill_bottle
app: teleop
description: Thumb-index pinch lifts a pill bottle, carries it ~0.3 m and sets it down.
random:
  bx: [0.925, 0.935]
  by: [-0.30, -0.28]
  gx: [0.06, 0.10]
  gy: [-0.30, -0.27]
time_limit: 10.5
scene:
  robot: true
  table: true
  objects:
    - {name: pill_bottle, pos: [$bx, $by, 0.66]}
  region: {center: [0.92, -0.33, 0.695], half: [0.3, 0.3],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.06, $by + 0.035]}
  - down: {index: [$bx - 0.04, $by - 0.035]}
  - wait: 0.5
  - move: {to: {thumb: [$bx, $by + 0.032], index: [$bx, $by - 0.032]}, duration: 1.0}
  - move: {to: {thumb: [$bx, $by + 0.011], index: [$bx, $by - 0.011]}, duration: 0.5}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$bx + $gx, $by + $gy + 0.011], index: [$bx + $gx, $by + $gy - 0.011]}, duration: 3.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index]
  - wait: 1.0
success:
  - {name: carried, measure: object_rise, object: pill_bottle, during: [3.6, 6.6], min: 0.02}
  - {name: at_goal, measure: object_goal_distance, object: pill_bottle, goal: [$bx + $gx, $by + $gy], max: 0.04}
  - {name: upright_low, measure: object_rise, object: pill_bottle, min: -0.01}
  - {name: upright_high, measure: object_rise, object: pill_bottle, max: 0.01}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.97, -0.40, 0.7], distance: 0.8, azimuth: 160, elevation: -30}
