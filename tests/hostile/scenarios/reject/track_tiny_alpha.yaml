name: c
app: cloth
track:
  tilt_alpha: 1e-12
  tilt: [{t: 0, pitch: 0.1}]
success:
  - {measure: finite, min: 1}
