texanim: 1
base:
  - fbm: {weight: {f: {p: 2}}}
