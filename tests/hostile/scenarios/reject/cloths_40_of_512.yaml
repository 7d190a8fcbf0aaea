name: c
app: cloth
scene:
  cloths:
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
    - {particles: [512, 512]}
success:
  - {measure: finite, min: 1}
