name: c
app: cloth
operator:
  - wait: 1
track:
  touches:
    - {id: 1, keys: [[0, 0.5, 0.5], [1, 0.6, 0.5]]}
success:
  - {measure: finite, min: 1}
