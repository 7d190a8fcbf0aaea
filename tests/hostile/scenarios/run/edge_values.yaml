name: edge
app: cloth
time_limit: 0.1
scene:
  cloths:
    - {center: [100, -100], size: [20, 0.02], particles: [512, 2], mass: 1e-6}
success:
  - {measure: finite, min: 1}
