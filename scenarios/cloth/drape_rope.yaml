# A cloth draped over a laundry line (thesis ch. 4: "perhaps an optional collision
# detection scheme such as basic particle-particle repulsion might appeal to certain
# users ... the proposed repulsion scheme may suffice for some interesting effects
# such as the ability to drape cloths over a laundry line modeled as a thin rope").
# The line is cloth 0 with `fixed: true`: three rows of fixed particles 5 mm apart
# along x, 6 mm across (a tape 1.2 cm wide, with no gap a particle fits through at
# the 8 mm thickness). Cloth 1 (48 x 48 particles, 8.5 mm apart) falls onto it from
# 2 cm above and must hang there: its middle on the line, its corners clear of the
# floor. With the thesis's solver (no repulsion) it falls through the line onto the
# floor. Four substeps: at one, the falling cloth moves 1.6 cm a substep and passes
# between two checks.
name: cloth_drape_rope
app: cloth
description: A cloth falls onto a laundry line of particles and hangs over it.
time_limit: 3.0
scene:
  solver: {repulsion: 0.008, substeps: 4}
  cloths:
    - {center: [0, 0], size: [1.0, 0.012], particles: [201, 3], z: 0.25, fixed: true}
    - {center: [0, 0], size: [0.4, 0.4], particles: [48, 48], z: 0.27, mass: 0.05}
operator:
  - wait: 3.0
success:
  - {measure: max_height, cloth: 1, min: 0.25}
  - {measure: min_corner_height, cloth: 1, min: 0.02}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0.15], distance: 1.2, azimuth: 30, elevation: -20}
