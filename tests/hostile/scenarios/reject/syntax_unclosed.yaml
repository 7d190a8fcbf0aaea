name: c
app: cloth
scene: {cloths: [
success:
  - {measure: finite, min: 1}
