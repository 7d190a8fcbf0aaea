name: c
app: cloth
seed: abc
success:
  - {measure: finite, min: 1}
