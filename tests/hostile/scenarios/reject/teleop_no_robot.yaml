name: t
app: teleop
success:
  - {measure: finite, min: 1}
