name: c
app: cloth
success:
  - {measure: finite, min: 1, at: -1}
