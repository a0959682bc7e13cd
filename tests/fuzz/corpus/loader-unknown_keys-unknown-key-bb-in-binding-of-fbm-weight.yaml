texanim: 1
base:
  - fbm: {weight: {a: 1, bb: 3}}
