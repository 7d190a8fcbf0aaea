name: c
app: cloth
scene:
  cloths:
    - {z: 11}
success:
  - {measure: finite, min: 1}
