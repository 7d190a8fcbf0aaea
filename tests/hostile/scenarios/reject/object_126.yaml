name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: a b}
success:
  - {measure: finite, min: 1}
