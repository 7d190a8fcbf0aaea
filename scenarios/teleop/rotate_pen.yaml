# Two-finger rotation of a pen (thesis fig. 3.10): the pen lies across the hand's path
# (along y) just in front of the start pose's thumb; the thumb lands behind its +y half
# and the index in front of its -y half, 19 mm from its axis (the pen is 14 mm thick),
# and the five touches turn -100 degrees (clockwise seen from above) about the pen's
# centre in 4 s: thumb and index push its two halves in opposite directions, a couple
# that turns it without moving it. Middle, ring and little are active only to keep them
# out of the way: they land 3-4.5 cm in front of the pen beyond the index (a finger left
# in the rest posture hangs ~1 cm above the table and sweeps the pen) and turn with the
# others without touching it. The device then tilts up (the region and the fingers rise
# ~3 cm) before the fingers lift off, so the released fingers do not drag the pen.
# Region z 0.666: the fingertips push the pen's side at about its axis height.
# Criteria: turned = pen yaw about z at the end <= -70 degrees (the pen lags the fingers
# by 10-25 degrees: it slips); stayed = its centre moved <= 3 cm; on_table = its origin,
# on the barrel's surface (it circles the axis by +-7 mm when the pen rolls), within
# -1..+2 cm of its start height all run (not lifted, not fallen); longest_stall_s
# <= 1 s; finite state.
# Measured with the default IK (the thesis's known world and stall rule, avoidance):
# 20/20 seeds 0..19 (turn 82-84 degrees, centre moved <= 2.8 cm, no stalled step).
name: teleop_rotate_pen
app: teleop
description: Thumb and index push the two halves of a pen in opposite directions and turn it ~80 degrees.
random:
  bx: [0.865, 0.875]
  by: [-0.30, -0.28]
time_limit: 9.0
scene:
  robot: true
  table: true
  objects:
    - {name: pen, pos: [$bx, $by, 0.66], yaw_deg: 90}
  region: {center: [0.92, -0.33, 0.666], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.019, $by + 0.035]}
  - down: {index: [$bx + 0.019, $by - 0.03]}
  - down: {middle: [$bx + 0.045, $by - 0.05]}
  - down: {ring: [$bx + 0.04, $by - 0.072]}
  - down: {little: [$bx + 0.03, $by - 0.094]}
  - wait: 0.8
  - rotate: {fingers: [thumb, index, middle, ring, little], about: [$bx, $by], angle_deg: -100, duration: 4.0}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 0.6
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: turned, measure: object_yaw_deg, object: pen, max: -70}
  - {name: stayed, measure: object_displacement, object: pen, max: 0.03}
  - {name: on_table_low, measure: object_rise, object: pen, during: [0, 9.0], min: -0.01}
  - {name: on_table_high, measure: object_rise, object: pen, during: [0, 9.0], max: 0.02}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.88, -0.30, 0.66], distance: 0.45, azimuth: 0, elevation: -75}
