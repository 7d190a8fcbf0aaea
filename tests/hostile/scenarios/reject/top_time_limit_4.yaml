name: c
app: cloth
time_limit: 36000
success:
  - {measure: finite, min: 1}
