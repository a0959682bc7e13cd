texanim: 1
base:
  - fbm: {weight: {a: 10, b: 10}}
