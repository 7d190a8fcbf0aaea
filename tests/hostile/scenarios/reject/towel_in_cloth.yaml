name: c
app: cloth
scene:
  towel: {}
success:
  - {measure: finite, min: 1}
