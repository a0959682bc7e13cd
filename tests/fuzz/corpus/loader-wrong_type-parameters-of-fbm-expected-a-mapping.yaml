texanim: 1
base:
  - fbm: 3
