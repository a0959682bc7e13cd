texanim: 1
base:
  - fbm: {weight: {f: [smoothstep]}}
