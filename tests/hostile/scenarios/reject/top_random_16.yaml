name: c
app: cloth
random: {a: [2, 1]}
success:
  - {measure: finite, min: 1}
