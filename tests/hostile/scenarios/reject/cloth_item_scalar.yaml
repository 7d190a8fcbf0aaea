name: c
app: cloth
scene:
  cloths:
    - 3
success:
  - {measure: finite, min: 1}
