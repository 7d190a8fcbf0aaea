name: c
app: cloth
scene:
  cloths: {a: 1}
success:
  - {measure: finite, min: 1}
