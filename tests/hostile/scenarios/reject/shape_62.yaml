name: c
app: cloth
scene:
  shapes:
    - {type: box, center: [0, 0, 0]}
success:
  - {measure: finite, min: 1}
