# Sliding a screwdriver 0.2 m with a pinch (thesis §3.6, the slide task: "testers were
# very successful with the screwdriver ... a pinch gesture involving at least 2 fingers").
# The screwdriver lies across the hand's path (along y, shaft to +y) just in front of the
# start pose's thumb and behind its fingertips, so all five fingertips drop straight down
# around it: the thumb behind the hexagonal handle, index and middle in front, at the
# centre of mass (2.9 cm from the handle's centre towards the shaft); ring and little land
# in front of it beyond the middle, active only so they do not hang in the rest posture
# over the handle. The thumb's tip site then closes to 2.8 cm behind the handle's axis and
# index and middle to 1.3 cm in front of it (the thumb lies horizontal, its front end
# ~1.9 cm ahead of its tip site; the handle is 1.5 cm to its corners), squeezing it, and
# the five touches slide 0.2 m in a direction drawn from the seed (0-60 degrees to the
# right of +x). Region z 0.666: the thumb's axis
# and the index's tip meet the handle near its axis height (13 mm), so the pinch neither
# rides over it nor wedges it up.
# Criteria: at_goal = handle centre's xy distance from start + 0.2 m (cos a, sin a)
# <= 0.035 m; on_table = its origin never rises > 1 cm (not lifted out of the pinch;
# turning onto the next flat of the hexagon raises the origin 6.5 mm); longest_stall_s
# <= 1 s; finite state.
# Measured with the default IK (the thesis's known world and stall rule, avoidance):
# 20/20 seeds 0..19 (goal error 1.2-2.4 cm, origin rose <= 0.8 cm, no stalled step).
name: teleop_slide_screwdriver
app: teleop
description: Thumb against index and middle pinch a screwdriver's handle and slide it 0.2 m across the table.
random:
  bx: [0.86, 0.87]
  by: [-0.31, -0.29]
  a: [-60, 0]
time_limit: 8.0
scene:
  robot: true
  table: true
  objects:
    - {name: screwdriver, pos: [$bx, $by, 0.66], yaw_deg: 90}
  region: {center: [0.92, -0.38, 0.666], half: [0.26, 0.24],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.05, $by + 0.029]}
  - down: {index: [$bx + 0.03, $by + 0.029]}
  - down: {middle: [$bx + 0.032, $by + 0.007]}
  - down: {ring: [$bx + 0.035, $by - 0.015]}
  - down: {little: [$bx + 0.035, $by - 0.037]}
  - wait: 0.5
  - move: {to: {thumb: [$bx - 0.028, $by + 0.029], index: [$bx + 0.013, $by + 0.029], middle: [$bx + 0.013, $by + 0.007]}, duration: 0.8}
  - wait: 0.3
  - move:
      to: {thumb: [$bx - 0.028 + 0.2 * cos(deg($a)), $by + 0.029 + 0.2 * sin(deg($a))],
           index: [$bx + 0.013 + 0.2 * cos(deg($a)), $by + 0.029 + 0.2 * sin(deg($a))],
           middle: [$bx + 0.013 + 0.2 * cos(deg($a)), $by + 0.007 + 0.2 * sin(deg($a))],
           ring: [$bx + 0.035 + 0.2 * cos(deg($a)), $by - 0.015 + 0.2 * sin(deg($a))],
           little: [$bx + 0.035 + 0.2 * cos(deg($a)), $by - 0.037 + 0.2 * sin(deg($a))]}
      duration: 4.0
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: screwdriver,
     goal: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))], max: 0.035}
  - {name: on_table, measure: object_rise, object: screwdriver, during: [0, 8.0], max: 0.01}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.92, -0.36, 0.66], distance: 0.55, azimuth: 0, elevation: -75}
