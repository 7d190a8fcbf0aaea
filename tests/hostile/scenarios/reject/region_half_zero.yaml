name: c
app: cloth
scene:
  region: {half: [0, 1]}
success:
  - {measure: finite, min: 1}
