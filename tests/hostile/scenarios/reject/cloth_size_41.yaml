name: c
app: cloth
scene:
  cloths:
    - {size: [0, 1]}
success:
  - {measure: finite, min: 1}
