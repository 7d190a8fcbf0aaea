name: c
app: cloth
scene:
  cloths:
    - {tear_ratio: [1e300, 2, 2]}
success:
  - {measure: finite, min: 1}
