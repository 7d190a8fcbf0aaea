name: c
app: cloth
scene:
  cloths:
    - {center: [.inf, 0]}
success:
  - {measure: finite, min: 1}
