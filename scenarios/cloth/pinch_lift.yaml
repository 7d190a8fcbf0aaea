# Pinch-lifting (thesis fig. 1.3): two fingers pinch the cloth's centre and slide
# up the pad; the pinched region must rise at least the commanded height.
name: cloth_pinch_lift
app: cloth
description: Pinch the centre with two fingers and raise it 15 cm.
time_limit: 3.0
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24]}
operator:
  - down: {a: [-0.012, 0.0], b: [0.012, 0.0]}
  - wait: 0.1
  - raise: {fingers: [a, b], dz: 0.15, duration: 1.0}
  - wait: 1.0
  - up: [a, b]
  - wait: 0.5
success:
  - {name: lifted, measure: max_height, min: 0.15, at: 2.0}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0.05], distance: 1.0, azimuth: 60, elevation: -25}
