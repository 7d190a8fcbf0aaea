# Sticking by the exact contact area (thesis ch. 4: "if we can stick particles based on
# exact touch contact areas instead of assuming circular finger area contacts, the
# user will be able to tear cloth more realistically because the exact cloth area
# that is immobilized during tearing can be modeled"; §2.5: users "often produce small
# scraps the size of their finger tips"). Two touches report long 2Dblb ellipses (the
# sides of two hands laid on the pad, 4 cm by 37 cm): one holds the left half along
# the whole split line, the other pulls the right half away; exactly two halves remain.
name: cloth_ellipse_tear
app: cloth
description: Two hand-edge contact ellipses tear a cloth into exactly two halves.
time_limit: 3.0
scene:
  contact: ellipse
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [24, 24], tear_ratio: [1.4, 1.6, 3.0]}
track:
  touches:
    - {id: 1, ellipse: [0.04, 0.5, 0], keys: [[0.05, 0.44, 0.5], [1.9, 0.44, 0.5]]}
    - {id: 2, ellipse: [0.04, 0.5, 0], keys: [[0.05, 0.56, 0.5], [0.85, 0.80, 0.5], [0.9, 0.80, 0.5]]}
success:
  - {measure: pieces, min: 2, max: 2}
  - {measure: smallest_piece_fraction, min: 0.4}
  - {measure: finite, min: 1}
camera: {lookat: [0.1, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
