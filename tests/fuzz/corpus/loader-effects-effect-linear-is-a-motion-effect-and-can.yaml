texanim: 1
base:
  - linear: {}
