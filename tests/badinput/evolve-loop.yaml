texanim: 1
loop: true
base:
  - fbm: {evolve: {a: 1, b: 2}}
