name: c
app: cloth
seed: -1
success:
  - {measure: finite, min: 1}
