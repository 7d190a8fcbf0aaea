name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: ../table}
success:
  - {measure: finite, min: 1}
