name: c
app: 3
success:
  - {measure: finite, min: 1}
