name: c
app: cloth
scene:
  cloths:
    - {z: -1}
success:
  - {measure: finite, min: 1}
