name: c
app: cloth
scene:
  shapes:
    - {type: capsule, center: [0, 0, 0], radius: 0.1}
success:
  - {measure: finite, min: 1}
