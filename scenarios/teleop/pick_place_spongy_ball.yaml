# Spongy-ball pick-and-place over 0.4 m (thesis §3.6: pick-and-place of a ball over
# 0.4 m). A four-finger pinch at the ball's equator (region z 0.695): the thumb on the
# +y side, index, middle and ring in an arc on the -y side (targets 6-9 mm inside the
# 35 mm radius: the soft ball squashes). Making the ring finger active keeps it beside
# the ball: left at rest it ended up under the lifted ball and held it off the table
# after release (3-finger version: 1/20). The device tilts up 18 degrees (the region
# rises ~6 cm), the pinch carries the ball 0.4 m towards the robot and to its right
# (start x 1.03-1.07, y -0.33..-0.27; heading 205-220 degrees from +x, drawn from the
# seed), so start and goal both lie where the arm reaches comfortably (goals near
# y = -0.6 at x ~ 1 are at the arm's reach limit). The device tilts down, the thumb
# lifts first, then the three fingers (releasing all at once left the ball wedged).
# Criteria: carried = ball height gain, worst over the carry (3.6-7.4 s), >= 2 cm;
# at_goal = ball's xy distance from the goal at the end <= 0.04 m; on_table = its
# height gain at the end within +-1 cm (resting on the table, not held); finite state.
# No stall criterion: the IK flags stalls during the squeeze and carry (the ring's
# middle phalanx meets the index, a non-neighbour pair) while the carry proceeds.
# Measured: 20/20 seeds 0..19.
# IK: pre_wave. This script was tuned on the IK before issue 11 (objects in the IK's
# collision world, stall fallbacks, no avoidance): its squeeze depths and finger poses
# fit that solver. With the thesis's known world and avoidance (the default) it
# succeeds on 0/20 of seeds 0..19 (the fingers now reach their targets inside the ball and squeeze it out of the pinch: it falls off the table)
# Re-scripting it for the default IK is issue 12's work.
name: teleop_pick_place_spongy_ball
app: teleop
description: Four-finger pinch lifts a spongy ball, carries it 0.4 m and sets it down.
random:
  bx: [1.03, 1.07]
  by: [-0.33, -0.27]
  a: [205, 220]
time_limit: 11.5
ik: {pre_wave: true}
scene:
  robot: true
  table: true
  objects:
    - {name: spongy_ball, pos: [$bx, $by, 0.66]}
  region: {center: [0.85, -0.35, 0.695], half: [0.4, 0.45],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.14, $by + 0.03]}
  - down: {index: [$bx - 0.075, $by - 0.03]}
  - down: {middle: [$bx - 0.07, $by - 0.052]}
  - down: {ring: [$bx - 0.075, $by - 0.074]}
  - wait: 0.5
  - move: {to: {thumb: [$bx, $by + 0.05], index: [$bx - 0.024, $by - 0.04], middle: [$bx, $by - 0.05], ring: [$bx + 0.024, $by - 0.04]}, duration: 1.0}
  - move: {to: {thumb: [$bx, $by + 0.027], index: [$bx - 0.022, $by - 0.019], middle: [$bx, $by - 0.028], ring: [$bx + 0.022, $by - 0.019]}, duration: 0.5}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$bx + 0.4 * cos(deg($a)), $by + 0.4 * sin(deg($a)) + 0.027], index: [$bx + 0.4 * cos(deg($a)) - 0.022, $by + 0.4 * sin(deg($a)) - 0.019],
                middle: [$bx + 0.4 * cos(deg($a)), $by + 0.4 * sin(deg($a)) - 0.028], ring: [$bx + 0.4 * cos(deg($a)) + 0.022, $by + 0.4 * sin(deg($a)) - 0.019]}, duration: 4.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: thumb
  - wait: 0.4
  - up: [index, middle, ring]
  - wait: 1.5
success:
  - {name: carried, measure: object_rise, object: spongy_ball, during: [3.6, 7.4], min: 0.02}
  - {name: at_goal, measure: object_goal_distance, object: spongy_ball, goal: [$bx + 0.4 * cos(deg($a)), $by + 0.4 * sin(deg($a))], max: 0.04}
  - {name: on_table_low, measure: object_rise, object: spongy_ball, min: -0.01}
  - {name: on_table_high, measure: object_rise, object: spongy_ball, max: 0.01}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.42, 0.7], distance: 0.9, azimuth: 160, elevation: -30}
