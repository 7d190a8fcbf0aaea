name: c
app: cloth
time_limit: soon
success:
  - {measure: finite, min: 1}
