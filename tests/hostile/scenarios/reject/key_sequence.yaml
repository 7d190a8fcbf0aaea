name: c
app: cloth
random:
  [a, b]: [0, 1]
success:
  - {measure: finite, min: 1}
