texanim: 1
base:
  - fbm: {scale: 4x}
