name: c
app: cloth
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
operator:
  - rotate: {fingers: [a], about: [0, 0], angle_deg: 90, duration: 1}
success:
  - {measure: finite, min: 1}
