name: c
app: cloth
scene:
  shapes:
    - {type: box, center: [0, 0, 0], half: [-1, 1, 1]}
success:
  - {measure: finite, min: 1}
