name: c
app: cloth
random: {a: [x, 1]}
success:
  - {measure: finite, min: 1}
