name: {a: b}
app: cloth
success:
  - {measure: finite, min: 1}
