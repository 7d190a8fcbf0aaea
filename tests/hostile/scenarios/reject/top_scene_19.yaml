name: c
app: cloth
scene: 3
success:
  - {measure: finite, min: 1}
