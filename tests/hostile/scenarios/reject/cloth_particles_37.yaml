name: c
app: cloth
scene:
  cloths:
    - {particles: [2.5, 2]}
success:
  - {measure: finite, min: 1}
