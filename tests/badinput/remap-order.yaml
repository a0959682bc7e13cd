texanim: 1
base: fbm
shapes:
  - remap: {lo: 0.8, hi: 0.2}
