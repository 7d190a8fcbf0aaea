name: c
app: cloth
time_limit: 1e400
success:
  - {measure: finite, min: 1}
