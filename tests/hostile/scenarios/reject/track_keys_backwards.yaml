name: c
app: cloth
track:
  touches:
    - {id: 1, keys: [[1, 0.5, 0.5], [0, 0.6, 0.5]]}
success:
  - {measure: finite, min: 1}
