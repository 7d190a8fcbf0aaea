name: c
app: cloth
track:
  tilt_alpha: 1e-6
  tilt: [[0, 0.1]]
success:
  - {measure: finite, min: 1}
