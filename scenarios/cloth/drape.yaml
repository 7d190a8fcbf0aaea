# Draping over a shape (thesis fig. 2.11): four corners are lifted with the hot-key,
# carried over a ball and lowered; after release no particle is left inside the
# ball and the cloth rests on it.
name: cloth_drape
app: cloth
description: Lift a cloth by its corners, carry it over a ball, let it drape.
time_limit: 6.0
scene:
  cloths:
    - {center: [-0.45, 0], size: [0.4, 0.4], particles: [24, 24]}
  shapes:
    - {type: sphere, center: [0.0, 0.0, 0.1], radius: 0.1}
  region: {center: [-0.2, 0, 0], half: [0.6, 0.45]}
operator:
  - hotkey: {lift: true}
  - down: {a: [-0.64, -0.19], b: [-0.26, -0.19], c: [-0.26, 0.19], d: [-0.64, 0.19]}
  - raise: {fingers: [a, b, c, d], dz: 0.3, duration: 1.0}
  - move: {to: {a: [-0.19, -0.19], b: [0.19, -0.19], c: [0.19, 0.19], d: [-0.19, 0.19]}, duration: 1.5}
  - up: [a, b, c, d]
  - wait: 2.5
success:
  - {measure: particles_inside, max: 0}
  - {name: rests_on_ball, measure: max_height, min: 0.19}
  - {measure: finite, min: 1}
camera: {lookat: [-0.1, 0, 0.05], distance: 1.3, azimuth: 60, elevation: -25}
