name: c
app: cloth
scene: []
success:
  - {measure: finite, min: 1}
