name: c
app: cloth
description: &d x
*d : 3
success:
  - {measure: finite, min: 1}
