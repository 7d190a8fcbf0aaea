name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: no_such_object}
success:
  - {measure: finite, min: 1}
