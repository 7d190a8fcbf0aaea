name: t
app: teleop
scene:
  robot: true
  towel: {}
success:
  - {measure: finite, min: 1}
