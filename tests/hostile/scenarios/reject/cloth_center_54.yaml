name: c
app: cloth
scene:
  cloths:
    - {center: [.nan, 0]}
success:
  - {measure: finite, min: 1}
