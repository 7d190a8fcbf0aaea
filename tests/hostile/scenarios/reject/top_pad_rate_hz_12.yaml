name: c
app: cloth
pad_rate_hz: 1e9
success:
  - {measure: finite, min: 1}
