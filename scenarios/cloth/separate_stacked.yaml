# Separating stacked cloths (thesis fig. 2.5): with "stick to top only", a finger on
# the overlap moves just the top cloth away; the bottom one stays.
name: cloth_separate_stacked
app: cloth
description: Stick-to-top-only drags the top cloth off the bottom one.
time_limit: 3.0
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [18, 18]}
    - {center: [0.05, 0.05], size: [0.3, 0.3], particles: [18, 18], z: 0.006}
operator:
  - hotkey: {stick_to_top: true}
  - down: {a: [0.0, 0.0], b: [0.08, 0.08]}
  - move: {to: {a: [0.3, 0.0], b: [0.38, 0.08]}, duration: 1.5}
  - up: [a, b]
  - wait: 1.0
success:
  - {measure: centroid_separation, min: 0.25}
  - {name: bottom_stays, measure: centroid_x, cloth: 0, max: 0.03, min: -0.03}
  - {measure: finite, min: 1}
camera: {lookat: [0.15, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
