name: c
app: cloth
success:
  - {measure: finite, min: 1, cloth: 99999999999}
