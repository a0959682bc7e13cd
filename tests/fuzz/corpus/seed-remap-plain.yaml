texanim: 1
frames: 4
loop: true
base: fbm
shapes:
  - remap: {lo: -40, hi: 40, curve: linear}
