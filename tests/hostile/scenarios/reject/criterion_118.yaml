name: c
app: cloth
success:
  - {measure: finite, min: 1, during: [2, 1]}
