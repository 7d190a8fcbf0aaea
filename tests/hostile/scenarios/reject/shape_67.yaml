name: c
app: cloth
scene:
  shapes:
    - {type: sphere, center: [0, 0, 0], radius: 0.1, friction: 2}
success:
  - {measure: finite, min: 1}
