name: c
app: cloth
camera: {elevation: 100}
success:
  - {measure: finite, min: 1}
