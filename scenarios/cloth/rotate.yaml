# Rotation (thesis fig. 2.12): four fingers turn a rectangular cloth about its
# centre by an angle drawn from the seed; its middle row must turn with them.
name: cloth_rotate
app: cloth
description: Four fingers rotate a cloth; it turns within 10 degrees of the fingers.
random:
  angle: [30, 80]
time_limit: 4.0
scene:
  cloths:
    - {center: [0, 0], size: [0.5, 0.3], particles: [30, 18]}
operator:
  - down: {a: [-0.18, -0.08], b: [0.18, -0.08], c: [0.18, 0.08], d: [-0.18, 0.08]}
  - rotate: {fingers: [a, b, c, d], about: [0, 0], angle_deg: $angle, duration: 2.0}
  - up: [a, b, c, d]
  - wait: 1.0
success:
  - {measure: rotation_deg, min: $angle - 10, max: $angle + 10}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
