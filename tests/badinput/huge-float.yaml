texanim: 1
base:
  - fbm: {scale: 1e400}
