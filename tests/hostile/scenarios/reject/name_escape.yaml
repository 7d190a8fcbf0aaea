name: "\e]0;pwned\a\e[2J"
app: cloth
success:
  - {measure: finite, min: 1}
