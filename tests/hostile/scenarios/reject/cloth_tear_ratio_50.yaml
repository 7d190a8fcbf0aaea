name: c
app: cloth
scene:
  cloths:
    - {tear_ratio: [1, 2]}
success:
  - {measure: finite, min: 1}
