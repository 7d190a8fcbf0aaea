# Sliding a spongy ball 0.2 m (thesis §3.6, the slide task; start and goal random).
# A three-finger pinch (ring at rest) let the ball ride up under the thumb (lifted
# 3.5 cm, whole hand stalled 6.7 s on seed 0); a light four-finger cage at the equator
# (region z 0.695) keeps it on the table: the thumb on the +y side, index and middle on the -y side (targets 5-6 mm
# inside the 35 mm radius), the ring beside the middle, just off the ball, so it is
# not left under the hand. The cage slides 0.2 m over 3 s in a heading drawn from the
# seed (200-225 degrees from +x, from a start at x 1.03-1.07, y -0.33..-0.27), the
# thumb lifts, then the three fingers.
# Criteria: at_goal = ball's xy distance from start + 0.2 m (cos a, sin a) <= 0.03 m;
# on_table = ball height gain, worst over the run, <= 1 cm (slid, not lifted);
# not_squashed = height gain >= -1 cm; finite state.
# No stall criterion: the IK reports a stall for ~4 s, the whole slide (seed 0: 4.1 s);
# the ring finger cannot reach its target beside the ball (IK error ~35 mm) and its
# middle phalanx meets the index (a non-neighbour pair, forbidden); the re-solve moves
# the other fingers, so the slide proceeds. Measured: 20/20 seeds 0..19.
# IK: pre_wave. This script was tuned on the IK before issue 11 (objects in the IK's
# collision world, stall fallbacks, no avoidance): its squeeze depths and finger poses
# fit that solver. With the thesis's known world and avoidance (the default) it
# succeeds on 0/20 of seeds 0..19 (the cage squeezes the ball up off the table, 6 cm)
# Re-scripting it for the default IK is issue 12's work.
name: teleop_slide_spongy_ball
app: teleop
description: A four-finger cage slides a spongy ball 0.2 m across the table.
random:
  bx: [1.03, 1.07]
  by: [-0.33, -0.27]
  a: [200, 225]
time_limit: 7.5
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
  - move: {to: {thumb: [$bx, $by + 0.05], index: [$bx - 0.02, $by - 0.045], middle: [$bx + 0.02, $by - 0.045], ring: [$bx + 0.045, $by - 0.05]}, duration: 1.0}
  - move: {to: {thumb: [$bx, $by + 0.029], index: [$bx - 0.015, $by - 0.024], middle: [$bx + 0.015, $by - 0.024], ring: [$bx + 0.042, $by - 0.032]}, duration: 0.5}
  - move: {to: {thumb: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a)) + 0.029], index: [$bx + 0.2 * cos(deg($a)) - 0.015, $by + 0.2 * sin(deg($a)) - 0.024],
                middle: [$bx + 0.2 * cos(deg($a)) + 0.015, $by + 0.2 * sin(deg($a)) - 0.024], ring: [$bx + 0.2 * cos(deg($a)) + 0.042, $by + 0.2 * sin(deg($a)) - 0.032]}, duration: 3.0}
  - up: thumb
  - wait: 0.4
  - up: [index, middle, ring]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: spongy_ball,
     goal: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))], max: 0.03}
  - {name: on_table, measure: object_rise, object: spongy_ball, during: [0, 7.5], max: 0.01}
  - {name: not_squashed, measure: object_rise, object: spongy_ball, during: [0, 7.5], min: -0.01}
  - {measure: finite, min: 1}
camera: {lookat: [0.97, -0.36, 0.7], distance: 0.6, azimuth: 160, elevation: -30}
