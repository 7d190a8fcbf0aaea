name: "two\nlines"
app: cloth
success:
  - {measure: finite, min: 1}
