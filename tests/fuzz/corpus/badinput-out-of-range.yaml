texanim: 1
base:
  - fbm: {octaves: 17}
