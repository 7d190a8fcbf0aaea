name: c
app: cloth
camera: {lookat: [1e300, 0, 0]}
success:
  - {measure: finite, min: 1}
