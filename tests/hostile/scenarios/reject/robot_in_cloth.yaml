name: c
app: cloth
scene:
  robot: true
success:
  - {measure: finite, min: 1}
