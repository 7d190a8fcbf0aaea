name: c
app: cloth
pad_rate_hz: 0
success:
  - {measure: finite, min: 1}
