# Bunching (thesis fig. 2.12): eight fingers around a cloth gather it towards its
# centre; its footprint (convex hull on the floor) must shrink by at least 40%.
name: cloth_bunch
app: cloth
description: Eight fingers gather a cloth; its footprint shrinks by at least 40%.
time_limit: 3.0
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
  - up: [a, b, c, d, e, f, g, h]
  - wait: 1.0
success:
  - {measure: footprint_ratio, max: 0.6}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.0, azimuth: 90, elevation: -60}
