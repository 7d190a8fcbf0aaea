# Spongy-ball pick-and-place (thesis §3.6: pick-and-place of a ball). A three-finger
# pinch: the thumb on one side of the ball at its equator (region z 0.695), index and
# middle side by side on the other (targets 8 mm inside the 35 mm radius: the soft
# ball squashes), the device tilts up 18 degrees (the region rises ~6 cm), the pinch
# carries the ball ~0.3 m (0.27-0.3 m towards -y; the thesis's 0.4 m is past this
# start's comfortable reach) to a goal drawn from the seed, the device tilts down and
# the fingers lift off. With only thumb and index the inactive middle finger, beside
# the index, touched the lifted ball and the IK stalled the carry.
# Criteria: carried = ball height gain, worst over the carry (3.6-6.6 s), >= 2 cm;
# at_goal = ball's xy distance from the goal at the end <= 0.04 m; on_table = its
# height gain at the end within +-1 cm (resting on the table, not held); finite state.
# The IK flags stalls during the squeeze and carry (a non-fingertip link of a pinching
# finger meets the ball) but the carry proceeds, so there is no stall criterion.
# FRAGILE: passes on the default seed but on 1 of seeds 0..19 only: on most seeds the
# inactive ring finger ends up under the ball, the fingertips slide up over it and the
# pinch loses it, or the ball, released from ~4 cm (the tilt-down stalls), rolls away.
name: teleop_pick_place_spongy_ball
app: teleop
description: Three-finger pinch lifts a spongy ball, carries it ~0.3 m and sets it down.
random:
  bx: [0.95, 0.96]
  by: [-0.30, -0.28]
  gx: [0.06, 0.10]
  gy: [-0.30, -0.27]
time_limit: 10.5
scene:
  robot: true
  table: true
  objects:
    - {name: spongy_ball, pos: [$bx, $by, 0.66]}
  region: {center: [0.92, -0.33, 0.695], half: [0.3, 0.3]}
operator:
  - down: {thumb: [$bx - 0.14, $by + 0.03]}
  - down: {index: [$bx - 0.07, $by - 0.03]}
  - down: {middle: [$bx - 0.065, $by - 0.055]}
  - wait: 0.5
  - move: {to: {thumb: [$bx, $by + 0.05], index: [$bx - 0.02, $by - 0.045], middle: [$bx + 0.02, $by - 0.045]}, duration: 1.0}
  - move: {to: {thumb: [$bx, $by + 0.027], index: [$bx - 0.015, $by - 0.022], middle: [$bx + 0.015, $by - 0.022]}, duration: 0.5}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$bx + $gx, $by + $gy + 0.027], index: [$bx + $gx - 0.015, $by + $gy - 0.022],
                middle: [$bx + $gx + 0.015, $by + $gy - 0.022]}, duration: 3.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index, middle]
  - wait: 1.5
success:
  - {name: carried, measure: object_rise, object: spongy_ball, during: [3.6, 6.6], min: 0.02}
  - {name: at_goal, measure: object_goal_distance, object: spongy_ball, goal: [$bx + $gx, $by + $gy], max: 0.04}
  - {name: on_table_low, measure: object_rise, object: spongy_ball, min: -0.01}
  - {name: on_table_high, measure: object_rise, object: spongy_ball, max: 0.01}
  - {measure: finite, min: 1}
camera: {lookat: [0.97, -0.40, 0.7], distance: 0.8, azimuth: 160, elevation: -30}
