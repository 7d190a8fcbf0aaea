name: c
app: cloth
seed: 99999999999999999999999
success:
  - {measure: finite, min: 1}
