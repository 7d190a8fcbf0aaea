name: c
app: cloth
success:
  - {measure: finite, min: 1, name: "\e[31mred"}
