name: c
app: cloth
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
operator:
  - raise: {fingers: a, dz: 0.1, duration: 1}
success:
  - {measure: finite, min: 1}
