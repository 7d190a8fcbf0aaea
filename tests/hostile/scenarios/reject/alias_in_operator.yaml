name: c
app: cloth
x: &w
  - wait: 1
operator: [*w, *w]
success:
  - {measure: finite, min: 1}
