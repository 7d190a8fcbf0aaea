name: c
app: cloth
scene:
  cloths:
    - {colour: red}
success:
  - {measure: finite, min: 1}
