name: c
app: cloth
scene:
  cloths:
    - {mass: 0}
success:
  - {measure: finite, min: 1}
