name: c
app: cloth
track:
  rate_hz: 100000
  touches:
    - {id: 1, keys: [{t: 0, u: 0.5, v: 0.5}, {t: 1, u: 0.6, v: 0.5}]}
success:
  - {measure: finite, min: 1}
