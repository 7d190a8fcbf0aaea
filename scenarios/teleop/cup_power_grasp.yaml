# Four-finger power grasp on the opening of a cup, and lift (thesis fig. 3.12: "a
# power grasp on the opening of a cup using a four-fingered pinch gesture"). Thumb,
# index, middle and ring touch down behind the cup, the device tilts up (the region
# rises ~10 cm, above the 94 mm rim), the fingers spread around the opening (thumb on
# the near side, the three fingers on the far side), the device tilts down so the
# fingertips sit ~1.4 cm below the rim outside the wall, the four fingers pinch in
# (targets 8 mm inside the 40 mm radius) and the device tilts up to lift the cup.
# The cup's place is drawn from the seed.
# Criteria: lifted = cup height gain, worst over the hold (9.0-11.8 s), >= 3 cm;
# longest_stall_s <= 0.5 s; finite state.
name: teleop_cup_power_grasp
app: teleop
description: Four fingertips pinch a cup's rim from outside and lift it.
random:
  cx: [0.98, 1.0]
  cy: [-0.36, -0.30]
time_limit: 12.0
scene:
  robot: true
  table: true
  objects:
    - {name: cup, pos: [$cx, $cy, 0.66]}
  region: {center: [0.92, -0.33, 0.69], half: [0.3, 0.3],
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
  - wait: 2.0
success:
  - {name: lifted, measure: object_rise, object: cup, during: [9.0, 11.8], min: 0.03}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.97, -0.33, 0.72], distance: 0.7, azimuth: 160, elevation: -25}
