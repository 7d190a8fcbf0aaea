name: [x]
app: cloth
success:
  - {measure: finite, min: 1}
