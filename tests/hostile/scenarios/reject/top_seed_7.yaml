name: c
app: cloth
seed: 1.5
success:
  - {measure: finite, min: 1}
