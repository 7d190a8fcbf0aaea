# Non-sticky fingers smoothing wrinkles (thesis ch. 4: "We are also exploring the
# concept of 'non-sticky fingers'. Instead of sticking to sections of the cloth and
# moving them, such fingers slide along the surface of the cloth without adhering to
# any part of the cloth. In particular, 'non-sticky fingers' could be useful for
# smoothing out wrinkles on a cloth."). A cloth rippled across x (3 waves of 2 cm,
# 5.5% longer than its footprint) on a stiffer solver than the thesis's 5 x 1 (which
# lets a ripple on the floor collapse flat at once by compressing in-plane). In smooth
# mode two hands of five fingers of 5 cm radius (wider than a quarter of the ripple's
# 13 cm wavelength, so each presses a whole crest at once; measured: 3-3.5 cm fingers
# leave 17-80% of the variance, 4.5-5 cm ones none) press down in the middle and slide
# out past both edges; the height variance must fall by at least 80%.
name: cloth_smooth
app: cloth
description: Non-sticky fingers smooth a wrinkled cloth flat; height variance falls by 80%.
time_limit: 3.5
scene:
  solver: {iterations: 10, substeps: 8}
  finger_radius: 0.05
  cloths:
    - {center: [0, 0], size: [0.4, 0.3], particles: [17, 13], mass: 0.024, stiffness: [1, 1, 1], wrinkles: [0.02, 3]}
operator:
  - mode: smooth
  - down: {l1: [-0.01, -0.12], l2: [-0.01, -0.06], l3: [-0.01, 0.0], l4: [-0.01, 0.06], l5: [-0.01, 0.12],
           r1: [0.01, -0.12], r2: [0.01, -0.06], r3: [0.01, 0.0], r4: [0.01, 0.06], r5: [0.01, 0.12]}
  - move:
      to: {l1: [-0.3, -0.12], l2: [-0.3, -0.06], l3: [-0.3, 0.0], l4: [-0.3, 0.06], l5: [-0.3, 0.12],
           r1: [0.3, -0.12], r2: [0.3, -0.06], r3: [0.3, 0.0], r4: [0.3, 0.06], r5: [0.3, 0.12]}
      duration: 1.5
  - up: [l1, l2, l3, l4, l5, r1, r2, r3, r4, r5]
  - wait: 1.5
success:
  - {name: wrinkled_at_start, measure: height_variance_ratio, min: 0.7, at: 0.05}
  - {measure: height_variance_ratio, max: 0.2}
  - {measure: pieces, min: 1, max: 1}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 0.9, azimuth: 90, elevation: -35}
