# The thesis's cloth user test (§2.5): "users were requested to accomplish a series of
# simple planar operations, namely bunching, spreading, translation and rotation in
# this specific order ... On subsequent attempts, most users were able to perform the
# required sequence under 10 seconds." One scripted operator does the four in order;
# each is checked when it ends, and the whole sequence ends by 8 s.
name: cloth_user_test
app: cloth
description: Bunch, spread, translate and rotate one cloth, in that order, within 10 s.
time_limit: 8.0
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24]}
operator:
  # bunch (0 - 1.5 s)
  - down: {a: [-0.18, -0.18], b: [0.18, -0.18], c: [0.18, 0.18], d: [-0.18, 0.18],
           e: [0.0, -0.18], f: [0.18, 0.0], g: [0.0, 0.18], h: [-0.18, 0.0]}
  - move:
      to: {a: [-0.06, -0.06], b: [0.06, -0.06], c: [0.06, 0.06], d: [-0.06, 0.06],
           e: [0.0, -0.07], f: [0.07, 0.0], g: [0.0, 0.07], h: [-0.07, 0.0]}
      duration: 1.5
  # spread (1.5 - 3.0 s): the same fingers pull it out again
  - move:
      to: {a: [-0.2, -0.2], b: [0.2, -0.2], c: [0.2, 0.2], d: [-0.2, 0.2],
           e: [0.0, -0.2], f: [0.2, 0.0], g: [0.0, 0.2], h: [-0.2, 0.0]}
      duration: 1.5
  - up: [a, b, c, d, e, f, g, h]
  - wait: 0.3
  # translate (3.3 - 4.8 s) by (0.12, 0.05)
  - down: {p: [-0.1, 0.0], q: [0.1, 0.0], r: [0.0, 0.1], s: [0.0, -0.1]}
  - move: {to: {p: [0.02, 0.05], q: [0.22, 0.05], r: [0.12, 0.15], s: [0.12, -0.05]}, duration: 1.5}
  - up: [p, q, r, s]
  - wait: 0.3
  # rotate (5.1 - 7.1 s) by 45 degrees about the new centre
  - down: {p: [-0.03, -0.07], q: [0.27, -0.07], r: [0.27, 0.17], s: [-0.03, 0.17]}
  - rotate: {fingers: [p, q, r, s], about: [0.12, 0.05], angle_deg: 45, duration: 2.0}
  - up: [p, q, r, s]
  - wait: 0.5
success:
  - {name: bunched, measure: footprint_ratio, max: 0.6, at: 1.5}
  - {name: spread, measure: footprint_ratio, min: 0.85, at: 3.3}
  - {name: translated, measure: centroid_error, goal: [0.12, 0.05], max: 0.15, at: 5.1}
  - {name: rotated, measure: rotation_deg, min: 35, max: 55, at: 7.6}
  - {name: done_within_10s, measure: finite, min: 1, at: 7.6}
camera: {lookat: [0.06, 0.02, 0], distance: 1.2, azimuth: 90, elevation: -60}
