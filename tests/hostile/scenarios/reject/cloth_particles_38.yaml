name: c
app: cloth
scene:
  cloths:
    - {particles: [a, b]}
success:
  - {measure: finite, min: 1}
