name: c
app: cloth
time_limit: [1]
success:
  - {measure: finite, min: 1}
