name: out
app: cloth
time_limit: 0.5
scene:
  cloths:
    - {center: [0, 0], size: [0.3, 0.3], particles: [6, 6]}
operator:
  - down: {a: [0, 0]}
  - move: {to: {a: [90, 90]}, duration: 0.2}
  - up: a
success:
  - {measure: finite, min: 1}
