name: c
app: cloth
success:
  - {measure: finite, min: 1}
---
name: c
app: cloth
success:
  - {measure: finite, min: 1}
