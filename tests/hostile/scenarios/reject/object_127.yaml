name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: ""}
success:
  - {measure: finite, min: 1}
