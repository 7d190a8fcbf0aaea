name: c
app: cloth
track:
  touches:
    - {id: 1, keys: [[0, 2, 0.5]]}
success:
  - {measure: finite, min: 1}
