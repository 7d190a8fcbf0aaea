name: c
app: cloth
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
operator:
  - down: {a: ["((((((((((((((((((((1", 0]}
success:
  - {measure: finite, min: 1}
