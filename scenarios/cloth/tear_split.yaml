# Tearing that conserves area (thesis ch. 4: "our tearing model ... does not conserve
# total cloth area due to the direct removal of constraints ... A more accurate model
# of tearing would allow us to render shaded cloth properly as well as conserve total
# area"). The tear of fig. 1.1 (tear.yaml) with `tear: split`: an overstretched edge
# splits a particle instead of vanishing, so both halves keep every triangle and the
# pieces' total area equals the cloth's to 1%.
name: cloth_tear_split
app: cloth
description: Hold one half, pull the other; two pieces whose area is the cloth's to 1%.
time_limit: 3.0
scene:
  tear: split
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24], tear_ratio: [1.4, 1.6, 3.0]}
operator:
  - down: {l1: [-0.06, -0.16], l2: [-0.06, -0.08], l3: [-0.06, 0.0], l4: [-0.06, 0.08], l5: [-0.06, 0.16],
           r1: [0.06, -0.16], r2: [0.06, -0.08], r3: [0.06, 0.0], r4: [0.06, 0.08], r5: [0.06, 0.16]}
  - move: {to: {r1: [0.3, -0.16], r2: [0.3, -0.08], r3: [0.3, 0.0], r4: [0.3, 0.08], r5: [0.3, 0.16]}, duration: 0.8}
  - up: [l1, l2, l3, l4, l5, r1, r2, r3, r4, r5]
  - wait: 1.0
success:
  - {measure: pieces, min: 2, max: 2}
  - {measure: smallest_piece_fraction, min: 0.35}
  - {measure: area_ratio, min: 0.99, max: 1.01}
  - {measure: finite, min: 1}
camera: {lookat: [0.1, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
