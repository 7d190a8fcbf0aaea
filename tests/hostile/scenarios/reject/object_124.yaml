name: t
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: ../../../../etc/passwd}
success:
  - {measure: finite, min: 1}
