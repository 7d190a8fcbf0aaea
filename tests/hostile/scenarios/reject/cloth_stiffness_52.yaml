name: c
app: cloth
scene:
  cloths:
    - {stiffness: [2, 0, 0]}
success:
  - {measure: finite, min: 1}
