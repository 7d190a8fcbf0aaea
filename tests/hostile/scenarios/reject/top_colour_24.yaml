name: c
app: cloth
colour: red
success:
  - {measure: finite, min: 1}
