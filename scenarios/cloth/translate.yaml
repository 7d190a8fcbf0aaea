# Translation (thesis fig. 2.12): two sticky fingers slide the cloth across the floor.
# The goal displacement is drawn from the seed.
name: cloth_translate
app: cloth
description: Two fingers drag a cloth; its centroid must follow their displacement.
seed: 0
random:
  dx: [0.08, 0.16]
  dy: [-0.08, 0.08]
time_limit: 3.5
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24]}
operator:
  - down: {a: [-0.1, 0.0], b: [0.1, 0.0], c: [0.0, 0.1], d: [0.0, -0.1]}
  - move:
      to: {a: [-0.1 + $dx, $dy], b: [0.1 + $dx, $dy], c: [$dx, 0.1 + $dy], d: [$dx, -0.1 + $dy]}
      duration: 1.5
  - up: [a, b, c, d]
  - wait: 1.0
success:
  - {measure: centroid_error, goal: [$dx, $dy], max: 0.1}
  - {measure: finite, min: 1}
camera: {lookat: [0.05, 0, 0], distance: 1.3, azimuth: 90, elevation: -60}
