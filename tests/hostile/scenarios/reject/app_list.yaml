name: c
app: [cloth]
success:
  - {measure: finite, min: 1}
