name: c
app: cloth
success:
  - {measure: object_rise, min: 1}
