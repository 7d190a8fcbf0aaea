name: c
app: cloth
scene:
  shapes:
    - {type: sphere, center: [0, 1e300, 0], radius: 0.1}
success:
  - {measure: finite, min: 1}
