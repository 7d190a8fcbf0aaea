name: c
app: cloth
track:
  touches:
    - {id: 1, keys: [{t: 0, u: 2, v: 0.5}]}
success:
  - {measure: finite, min: 1}
