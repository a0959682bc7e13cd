texanim: 1
base:
  - fbm: {weight: {f: {kind: power, p: -1}}}
