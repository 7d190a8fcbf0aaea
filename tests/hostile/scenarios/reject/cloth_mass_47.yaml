name: c
app: cloth
scene:
  cloths:
    - {mass: -1}
success:
  - {measure: finite, min: 1}
