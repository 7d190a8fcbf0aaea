name: c
app: cloth
description: "café"
success:
  - {measure: finite, min: 1}
