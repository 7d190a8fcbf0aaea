name: c
app: cloth
time_limit: .nan
success:
  - {measure: finite, min: 1}
