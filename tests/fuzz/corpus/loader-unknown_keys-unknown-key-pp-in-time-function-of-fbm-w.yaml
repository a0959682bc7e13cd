texanim: 1
base:
  - fbm: {weight: {f: {kind: power, pp: 2}}}
