name: c
app: cloth
scene:
  cloths:
    - {mass: 0.1, mass: 0.2}
success:
  - {measure: finite, min: 1}
