name: c
app: cloth
random: [1, 2]
success:
  - {measure: finite, min: 1}
