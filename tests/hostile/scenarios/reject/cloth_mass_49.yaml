name: c
app: cloth
scene:
  cloths:
    - {mass: 1e-300}
success:
  - {measure: finite, min: 1}
