name: c
app: cloth
scene:
  cloths:
    - {particles: [513, 2]}
success:
  - {measure: finite, min: 1}
