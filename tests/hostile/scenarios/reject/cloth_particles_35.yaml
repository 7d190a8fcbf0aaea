name: c
app: cloth
scene:
  cloths:
    - {particles: [1, 1]}
success:
  - {measure: finite, min: 1}
