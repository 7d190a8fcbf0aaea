name: c
app: cloth
success:
  - {measure: bogus, min: 1}
