name: c
app: cloth
camera: {distance: 1e300}
success:
  - {measure: finite, min: 1}
