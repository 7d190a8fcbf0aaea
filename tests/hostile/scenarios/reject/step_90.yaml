name: c
app: cloth
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
operator:
  - pinch: {fingers: [a, a], at: [0, 0], width: 0.1}
success:
  - {measure: finite, min: 1}
