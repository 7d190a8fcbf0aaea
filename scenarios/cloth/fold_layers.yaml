# A fold that stays folded, its two layers one thickness apart (thesis ch. 4: "an
# optional collision detection scheme such as basic particle-particle repulsion might
# appeal to certain users seeking for physical correctness over manipulability").
# As in fold.yaml (fig. 2.13), three fingers with the lift hot-key lift the left edge,
# carry it over the right half and lay it down; with repulsion at 8 mm the upper layer rests on the lower one instead of in
# it: the median height of the upper layer over the lower is 6-10 mm (8.0 mm at the
# end), where the thesis's solver (no self-collision) lays both at one height (0 mm).
# The grid is 48 x 36 (8.5 mm spacing) so that a layer cannot sink through the
# other's cells (their half-diagonal, 6 mm, is under the thickness), and one substep:
# with 2 or 4 the stiffer bend constraints spring the fold open (fold_fraction 0.69,
# 0.49). Known weakness: left longer, the upper layer lifts (the gap 9.7 mm at 7 s;
# fold_fraction stays 0.83).
name: cloth_fold_layers
app: cloth
description: Fold a cloth in half; the two layers rest one thickness apart.
time_limit: 5.0
scene:
  solver: {repulsion: 0.008, substeps: 1}
  cloths:
    - {center: [0, 0], size: [0.4, 0.3], particles: [48, 36]}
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
  - {measure: layer_gap, min: 0.006, max: 0.010}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.0, azimuth: 60, elevation: -40}
