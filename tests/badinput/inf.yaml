texanim: 1
base:
  - fbm: {weight: -.inf}
