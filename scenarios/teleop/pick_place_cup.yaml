# Cup pick-and-place over 0.4 m with the four-finger power grasp on its opening
# (thesis §3.6: pick-and-place of a cup over 0.4 m, grasped as in fig. 3.12). Grasp and
# lift as in cup_power_grasp.yaml, then carry the cup 0.4 m towards the robot and to
# its right (start x 1.03-1.06, y -0.33..-0.27, heading 205-220 degrees from +x drawn
# from the seed), tilt down to set it on the table and release (fingers up). Carrying
# towards -y from x ~ 1 (the first version) lost the rim grasp on 13 of 20 seeds at
# 0.25-0.3 m: the arm reaches its limit near y = -0.6; this heading keeps start and
# goal where the arm reaches comfortably (goal x >= 0.68; closer, the wrist meets the
# pedestal).
# Criteria: carried = cup height gain, worst over the carry (8.2-12.1 s), >= 3 cm;
# at_goal = cup's xy distance from the goal at the end <= 0.04 m; upright = height
# gain at the end within +-1 cm; longest_stall_s <= 1 s; finite state.
# Release: after the set-down the four tips move in to 0.3 of their grasp radius (off
# the walls) in 0.5 s, then lift. Released from the walls directly, the cup leaned on
# the fingers left in its opening and ended 1.0-1.7 cm up on 3 of 20 seeds.
# Measured with the default IK (the thesis's known world and stall rule, avoidance):
# 19/20 seeds 0..19, where the release was tuned (seed 13 fails: the cup is carried
# only 0.6 cm up), and 20/20 seeds 100..119, not tuned on; no stalled step on either.
name: teleop_pick_place_cup
app: teleop
description: Four-finger rim grasp lifts a cup, carries it 0.4 m and sets it down.
random:
  cx: [1.03, 1.06]
  cy: [-0.33, -0.27]
  a: [205, 220]
time_limit: 17.5
scene:
  robot: true
  table: true
  objects:
    - {name: cup, pos: [$cx, $cy, 0.66]}
  region: {center: [0.85, -0.35, 0.69], half: [0.4, 0.45],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$cx - 0.17, $cy + 0.05]}
  - down: {index: [$cx - 0.095, $cy + 0.028]}
  - down: {middle: [$cx - 0.09, $cy]}
  - down: {ring: [$cx - 0.095, $cy - 0.028]}
  - wait: 0.3
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.8
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$cx - 0.06, $cy + 0.02], index: [$cx + 0.05, $cy + 0.04], middle: [$cx + 0.062, $cy], ring: [$cx + 0.05, $cy - 0.04]}, duration: 2.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 0.8
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$cx - 0.032, $cy + 0.005], index: [$cx + 0.023, $cy + 0.023], middle: [$cx + 0.032, $cy], ring: [$cx + 0.023, $cy - 0.023]}, duration: 1.0}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$cx + 0.4 * cos(deg($a)) - 0.032, $cy + 0.4 * sin(deg($a)) + 0.005],
                index: [$cx + 0.4 * cos(deg($a)) + 0.023, $cy + 0.4 * sin(deg($a)) + 0.023],
                middle: [$cx + 0.4 * cos(deg($a)) + 0.032, $cy + 0.4 * sin(deg($a))],
                ring: [$cx + 0.4 * cos(deg($a)) + 0.023, $cy + 0.4 * sin(deg($a)) - 0.023]}, duration: 4.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$cx + 0.4 * cos(deg($a)) - 0.0096, $cy + 0.4 * sin(deg($a)) + 0.0015], index: [$cx + 0.4 * cos(deg($a)) + 0.0069, $cy + 0.4 * sin(deg($a)) + 0.0069],
                middle: [$cx + 0.4 * cos(deg($a)) + 0.0096, $cy + 0.4 * sin(deg($a))], ring: [$cx + 0.4 * cos(deg($a)) + 0.0069, $cy + 0.4 * sin(deg($a)) - 0.0069]}, duration: 0.5}
  - up: [thumb, index, middle, ring]
  - wait: 1.5
success:
  - {name: carried, measure: object_rise, object: cup, during: [8.2, 12.1], min: 0.03}
  - {name: at_goal, measure: object_goal_distance, object: cup, goal: [$cx + 0.4 * cos(deg($a)), $cy + 0.4 * sin(deg($a))], max: 0.04}
  - {name: upright_low, measure: object_rise, object: cup, min: -0.01}
  - {name: upright_high, measure: object_rise, object: cup, max: 0.01}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.40, 0.72], distance: 0.9, azimuth: 160, elevation: -25}
