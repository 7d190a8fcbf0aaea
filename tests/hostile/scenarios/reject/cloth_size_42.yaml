name: c
app: cloth
scene:
  cloths:
    - {size: [100, 1]}
success:
  - {measure: finite, min: 1}
