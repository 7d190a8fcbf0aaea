name: c
app: cloth
scene:
  cloths:
    - {size: big}
success:
  - {measure: finite, min: 1}
