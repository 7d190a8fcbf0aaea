name: p
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: cup, pos: [0.8, -0.3, 0.66]}
operator:
  - pinch: {fingers: [thumb, index, middle], at: [0.5, -0.2], width: 0.08, angle_deg: 90, spread_deg: 40, close_to: 0.04, duration: 0.5}
  - pinch: {fingers: [a, b], on: cup, width: 0.1}
success:
  - {measure: finite, min: 1}
