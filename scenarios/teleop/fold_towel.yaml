# Folding a towel (thesis fig. 3.13: "a pinch, move-up, translate, move-down and
# release sequence"). Thumb and index touch down 2 cm inside the towel's near edge
# (its low-x side, the "left" half of fold_fraction) and close to a pinch: sliding
# towards each other they gather a ridge of the 0.1 kg towel between them, which
# friction holds while they squeeze it (docs/scenarios.md "The towel": nothing
# attaches it). The device tilts up 18 degrees so the region (and the pinch) rises
# ~6 cm, the pinch carries the edge 0.195 m across (+x) and 3 cm to +y (the hanging
# towel pulls the hand's load to -y by about as much), the device tilts down to lower
# it and the fingers release. The towel's place is drawn from the seed.
# Criteria: folded = fold_fraction (share of the near half's particles lying over the
# far half, in xy) >= 0.8; lifted = the highest particle at t = 3 s >= 4 cm above the
# table (0.70 m); held = >= 1 particle in static friction with a fingertip
# throughout lift and carry; centroid = the towel centroid moved about a quarter of
# the towel (+x 0.075 m): |displacement - goal| / |goal| <= 0.5; longest_stall_s
# <= 0.5 s; finite state.
# Seeds 0..19: 14/20 (issue 13). The failures: in four no particle is in static
# friction with a fingertip at some sample of lift and carry (held 0: the pinch slips
# for a moment; three of them still fold, 0.86-0.91), in two the fold falls short
# (folded 0.69-0.75, the pinch lost part of the ridge). Seeds 0..99: 48/100 (held
# fails in 31, folded in 32); seeds 100..199: 60/100 (folded 30, held 21, centroid
# 12, lifted 3): seeds 0..19 were a lucky fifth. Tried on 0..99 and not kept: closing
# the pinch to +-10 mm (27/100) or over 0.8 s (39/100), touching down 3 cm in (48/100);
# on 0..19: closing to +-5 mm (8/20), carrying over 4 s (12/20).
name: teleop_fold_towel
app: teleop
description: Pinch the towel's near edge, lift it with a tilt, carry it across, lower and release.
random:
  tx: [0.94, 0.96]
  ty: [-0.35, -0.31]
time_limit: 9.0
scene:
  robot: true
  table: true
  towel: {center: [$tx, $ty], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
  region: {center: [0.92, -0.33, 0.66], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$tx - 0.135, $ty + 0.02]}
  - down: {index: [$tx - 0.135, $ty - 0.02]}
  - wait: 0.5
  - move: {to: {thumb: [$tx - 0.135, $ty + 0.008], index: [$tx - 0.135, $ty - 0.008]}, duration: 0.5}
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move: {to: {thumb: [$tx + 0.06, $ty + 0.008 + 0.03], index: [$tx + 0.06, $ty - 0.008 + 0.03]}, duration: 3.0}
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index]
  - wait: 1.0
success:
  - {name: folded, measure: fold_fraction, min: 0.8}
  - {name: lifted, measure: max_height, at: 3.0, min: 0.70}
  - {name: held, measure: held_particles, during: [1.2, 5.0], min: 1}
  - {name: centroid, measure: centroid_error, goal: [0.075, 0], max: 0.5}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.33, 0.7], distance: 0.9, azimuth: 200, elevation: -35}
