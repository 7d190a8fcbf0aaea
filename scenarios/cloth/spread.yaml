# Spreading (thesis fig. 2.12): a bunched cloth is spread out again by fingers
# moving outwards; first bunched (footprint <= 60%), then spread (>= 85%).
name: cloth_spread
app: cloth
description: A cloth is bunched, then spread out again to most of its area.
time_limit: 5.0
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24]}
operator:
  - down: {a: [-0.18, -0.18], b: [0.18, -0.18], c: [0.18, 0.18], d: [-0.18, 0.18],
           e: [0.0, -0.18], f: [0.18, 0.0], g: [0.0, 0.18], h: [-0.18, 0.0]}
  - move:
      to: {a: [-0.06, -0.06], b: [0.06, -0.06], c: [0.06, 0.06], d: [-0.06, 0.06],
           e: [0.0, -0.07], f: [0.07, 0.0], g: [0.0, 0.07], h: [-0.07, 0.0]}
      duration: 1.5
  - wait: 0.5
  - move:
      to: {a: [-0.2, -0.2], b: [0.2, -0.2], c: [0.2, 0.2], d: [-0.2, 0.2],
           e: [0.0, -0.2], f: [0.2, 0.0], g: [0.0, 0.2], h: [-0.2, 0.0]}
      duration: 1.5
  - up: [a, b, c, d, e, f, g, h]
  - wait: 1.0
success:
  - {name: bunched, measure: footprint_ratio, max: 0.6, at: 2.0}
  - {name: spread, measure: footprint_ratio, min: 0.85}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.0, azimuth: 90, elevation: -60}
