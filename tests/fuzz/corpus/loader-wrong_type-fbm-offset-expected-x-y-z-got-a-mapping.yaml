texanim: 1
base:
  - fbm: {offset: {x: 1}}
