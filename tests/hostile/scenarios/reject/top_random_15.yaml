name: c
app: cloth
random: {a: 1}
success:
  - {measure: finite, min: 1}
