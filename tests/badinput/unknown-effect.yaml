texanim: 1
base:
  - fbn: {}
