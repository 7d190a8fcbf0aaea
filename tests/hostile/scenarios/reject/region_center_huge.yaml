name: c
app: cloth
scene:
  region: {center: [1e300, 0, 0]}
success:
  - {measure: finite, min: 1}
