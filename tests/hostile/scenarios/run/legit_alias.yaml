name: alias
app: cloth
time_limit: 0.2
scene:
  cloths:
    - &c {size: [0.3, 0.3], particles: [6, 6]}
    - *c
success:
  - {measure: finite, min: 1}
