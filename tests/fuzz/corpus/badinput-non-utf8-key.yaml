texanim: 1
base:
  - fbm: {scéle: 2}
