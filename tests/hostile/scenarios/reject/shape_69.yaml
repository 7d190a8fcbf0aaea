name: c
app: cloth
scene:
  shapes:
    - {type: sphere, radius: 0.1}
success:
  - {measure: finite, min: 1}
