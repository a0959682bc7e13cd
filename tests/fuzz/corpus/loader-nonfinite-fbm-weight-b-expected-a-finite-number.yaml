texanim: 1
base:
  - fbm: {weight: {a: 0, b: .nan}}
