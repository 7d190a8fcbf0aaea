# Stitching by a finger swipe (thesis ch. 4: "With these operations, the user will be
# able to cut or sew cloth by simple finger swipe gestures along cloth surfaces").
# Two cloths lie 2 cm apart; in stitch mode a swipe along the gap sews their facing
# edges; then two sticky fingers drag the left cloth away and the right one follows.
name: cloth_stitch
app: cloth
description: A swipe sews two cloths together; dragging one drags the other.
time_limit: 3.5
scene:
  cloths:
    - {center: [-0.11, 0], size: [0.2, 0.3], particles: [9, 13]}
    - {center: [0.11, 0], size: [0.2, 0.3], particles: [9, 13]}
operator:
  - mode: stitch
  - stroke: {path: [[0, -0.2], [0, 0], [0, 0.2]], duration: 0.5}
  - wait: 0.5
  - mode: manipulate
  - down: {a: [-0.15, -0.08], b: [-0.15, 0.08]}
  - move: {to: {a: [-0.3, -0.08], b: [-0.3, 0.08]}, duration: 1.0}
  - up: [a, b]
  - wait: 1.0
success:
  - {measure: pieces, min: 1, max: 1}
  - {measure: centroid_separation, max: 0.25}
  - {name: right_cloth_followed, measure: centroid_x, cloth: 1, max: 0.06}
  - {measure: edits_refused, max: 0}
  - {measure: finite, min: 1}
camera: {lookat: [-0.05, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
