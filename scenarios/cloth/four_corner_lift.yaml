# Lifting by hot-key (thesis fig. 2.6): four sticky fingers, one at each corner,
# raise the whole cloth; every corner must be above 10 cm while held.
name: cloth_four_corner_lift
app: cloth
description: Lift hot-key on, four corners raised 12 cm.
time_limit: 3.5
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24]}
operator:
  - hotkey: {lift: true}
  - down: {a: [-0.19, -0.19], b: [0.19, -0.19], c: [0.19, 0.19], d: [-0.19, 0.19]}
  - raise: {fingers: [a, b, c, d], dz: 0.12, duration: 1.0}
  - wait: 1.0
  - up: [a, b, c, d]
  - wait: 1.0
success:
  - {name: corners_held_up, measure: min_corner_height, min: 0.10, at: 2.0}
  - {name: dropped_after_release, measure: max_height, max: 0.02}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0.05], distance: 1.1, azimuth: 60, elevation: -25}
