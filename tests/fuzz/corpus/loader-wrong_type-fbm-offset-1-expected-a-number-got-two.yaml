texanim: 1
base:
  - fbm: {offset: [1, two, 3]}
