name: c
app: cloth
scene:
  cloths:
    - {particles: [99999999999, 2]}
success:
  - {measure: finite, min: 1}
