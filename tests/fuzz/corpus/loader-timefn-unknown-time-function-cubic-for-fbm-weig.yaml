texanim: 1
base:
  - fbm: {weight: {f: {kind: cubic}}}
