texanim: 1
base:
  - fbm: {lac: 3}
