name: c
app: cloth
description: [1, 2]
success:
  - {measure: finite, min: 1}
