# Sliding a pill bottle 0.2 m (thesis §3.6, the slide task; the gather-push of fig. 3.9
# on an upright cylinder). The five fingers touch down behind the bottle in the hand's
# rest spread (so the not-yet-active fingers do not sweep it), close into a concave
# arc (index, middle, ring against the bottle's back, thumb and little trailing), and
# push it 0.2 m in a direction drawn from the seed (25-40 degrees to the right of +x,
# so the goal stays >= 4 cm inside the table's far edge at x = 1.15). Region z is raised to 0.675 so the
# fingertips meet the bottle's side, not the table.
# Criteria: at_goal = bottle's xy distance from start + 0.2 m (cos a, sin a) <= 0.035 m;
# upright = bottle origin never drops (object_rise, worst over the run, > -0.01 m: a
# toppled or fallen bottle fails); longest_stall_s <= 1 s; finite state.
# Measured with the default IK (the thesis's known world and stall rule, avoidance):
# 20/20 seeds 0..19 (goal error 0.9-1.2 cm, never tipped, no stalled step).
name: teleop_slide_pill_bottle
app: teleop
description: Three fingertips in an arc push an upright pill bottle 0.2 m across the table.
random:
  bx: [0.92, 0.93]
  by: [-0.32, -0.27]
  a: [-40, -25]
time_limit: 8.0
scene:
  robot: true
  table: true
  objects:
    - {name: pill_bottle, pos: [$bx, $by, 0.66]}
  region: {center: [0.92, -0.33, 0.675], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.16, $by + 0.058]}
  - down: {index: [$bx - 0.073, $by + 0.022]}
  - down: {middle: [$bx - 0.07, $by]}
  - down: {ring: [$bx - 0.074, $by - 0.022]}
  - down: {little: [$bx - 0.082, $by - 0.044]}
  - wait: 0.5
  - move:
      to: {thumb: [$bx - 0.11, $by + 0.058], index: [$bx - 0.024, $by + 0.022], middle: [$bx - 0.031, $by],
           ring: [$bx - 0.024, $by - 0.022], little: [$bx - 0.045, $by - 0.046]}
      duration: 1.0
  - move:
      to: {thumb: [$bx - 0.11 + 0.2 * cos(deg($a)), $by + 0.058 + 0.2 * sin(deg($a))],
           index: [$bx - 0.024 + 0.2 * cos(deg($a)), $by + 0.022 + 0.2 * sin(deg($a))],
           middle: [$bx - 0.031 + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))],
           ring: [$bx - 0.024 + 0.2 * cos(deg($a)), $by - 0.022 + 0.2 * sin(deg($a))],
           little: [$bx - 0.045 + 0.2 * cos(deg($a)), $by - 0.046 + 0.2 * sin(deg($a))]}
      duration: 4.0
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: pill_bottle,
     goal: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))], max: 0.035}
  - {name: upright, measure: object_rise, object: pill_bottle, during: [0, 8.0], min: -0.01}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.33, 0.7], distance: 1.1, azimuth: 200, elevation: -35}
