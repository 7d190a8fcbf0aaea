# Folding (thesis fig. 2.13): with the lift hot-key on, three fingers pick up the
# left edge, carry it over the right half and lay it down; at least 80% of the left
# half must end above the right half.
name: cloth_fold
app: cloth
description: Lift the left edge with the hot-key, fold it over the right half.
time_limit: 5.0
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.3], particles: [24, 18]}
operator:
  - hotkey: {lift: true}
  - down: {a: [-0.19, -0.13], b: [-0.19, 0.0], c: [-0.19, 0.13]}
  - raise: {fingers: [a, b, c], dz: 0.12, duration: 0.8}
  - move: {to: {a: [0.17, -0.13], b: [0.17, 0.0], c: [0.17, 0.13]}, duration: 1.6}
  - raise: {fingers: [a, b, c], dz: -0.11, duration: 0.6}
  - up: [a, b, c]
  - hotkey: {lift: false}
  - wait: 1.5
success:
  - {measure: fold_fraction, min: 0.8}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.0, azimuth: 60, elevation: -40}
