name: c
app: cloth
track:
  rate_hz: 10000
  touches:
    - {id: 1, keys: [[0, 0.5, 0.5], [1e6, 0.6, 0.5]]}
success:
  - {measure: finite, min: 1}
