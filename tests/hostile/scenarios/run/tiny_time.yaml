name: tiny
app: cloth
time_limit: 0.01
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
success:
  - {measure: finite, min: 1}
