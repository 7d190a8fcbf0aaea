name: c
app: cloth
random: {a: [1, .inf]}
success:
  - {measure: finite, min: 1}
