texanim: 1
base:
  - fbm: {seed: 2.5}
