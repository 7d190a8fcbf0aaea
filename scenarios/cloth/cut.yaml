# Cutting by a finger swipe (thesis ch. 4: "We are also considering the support of
# manipulations such as cutting and stitching ... the user will be able to cut or sew
# cloth by simple finger swipe gestures along cloth surfaces"). In cut mode one swipe
# across the cloth splits the particles along it (both sides keep their triangles);
# then two sticky fingers pull the far half away and the near half stays.
name: cloth_cut
app: cloth
description: A swipe cuts the cloth in two halves that keep their area; one is pulled away.
time_limit: 3.0
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [17, 17]}
operator:
  - mode: cut
  - stroke: {path: [[-0.3, 0.01], [-0.1, 0.01], [0.1, 0.01], [0.3, 0.01]], duration: 0.5}
  - wait: 0.1
  - mode: manipulate
  - down: {a: [-0.1, 0.12], b: [0.1, 0.12]}
  - move: {to: {a: [-0.1, 0.27], b: [0.1, 0.27]}, duration: 0.8}
  - up: [a, b]
  - wait: 1.0
success:
  - {measure: pieces, min: 2, max: 2}
  - {measure: smallest_piece_fraction, min: 0.4}
  - {measure: area_ratio, min: 0.99, max: 1.01}
  - {measure: edits_refused, max: 0}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0.05, 0], distance: 1.1, azimuth: 90, elevation: -60}
