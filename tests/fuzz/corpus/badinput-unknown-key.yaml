texanim: 1
base:
  - fbm: {octave: 3}
