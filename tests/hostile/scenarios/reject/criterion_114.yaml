name: c
app: cloth
success:
  - {measure: finite}
