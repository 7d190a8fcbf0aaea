name: c
app: cloth
random:
  a: [0, 1]
  a: [2, 3]
success:
  - {measure: finite, min: 1}
