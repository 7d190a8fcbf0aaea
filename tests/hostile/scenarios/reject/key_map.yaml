name: c
app: cloth
{a: 1}: 2
success:
  - {measure: finite, min: 1}
