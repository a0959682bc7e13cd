texanim: 1
base:
  - fbm: {weight: {f: {kind: smoothstep, p: 2}}}
