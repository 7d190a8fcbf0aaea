name: c
app: cloth
time_limit: 2
time_limit: 3
success:
  - {measure: finite, min: 1}
