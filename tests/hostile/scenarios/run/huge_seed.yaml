name: seed
app: cloth
seed: 1099511627776
time_limit: 0.1
random: {a: [0, 1]}
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
success:
  - {measure: finite, min: 1}
