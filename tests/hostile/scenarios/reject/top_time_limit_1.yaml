name: c
app: cloth
time_limit: {a: 1}
success:
  - {measure: finite, min: 1}
