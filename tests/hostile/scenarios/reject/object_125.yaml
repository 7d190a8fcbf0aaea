name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: cup(}
success:
  - {measure: finite, min: 1}
