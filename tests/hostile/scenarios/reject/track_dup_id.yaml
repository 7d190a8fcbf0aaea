name: c
app: cloth
track:
  touches:
    - {id: 1, keys: [{t: 0, u: 0.5, v: 0.5}, {t: 1, u: 0.6, v: 0.5}]}
    - {id: 1, keys: [{t: 0, u: 0.5, v: 0.5}, {t: 1, u: 0.6, v: 0.5}]}
success:
  - {measure: finite, min: 1}
