name: c
app: cloth
scene:
  cloths:
    - {center: [1e300, 0]}
success:
  - {measure: finite, min: 1}
