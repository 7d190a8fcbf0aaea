name: c
app: cloth
success:
  - {measure: finite, min: 2, max: 1}
