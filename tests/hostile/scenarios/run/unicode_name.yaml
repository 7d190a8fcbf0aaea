name: "café 日本 🧵"
app: cloth
time_limit: 0.2
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
success:
  - {measure: finite, min: 1}
