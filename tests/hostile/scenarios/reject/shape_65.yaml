name: c
app: cloth
scene:
  shapes:
    - {type: sphere, center: [0, 0, 0], radius: 1e300}
success:
  - {measure: finite, min: 1}
