texanim: 1
frames: 4
loop: true
base: fbm
shapes:
  - scale: {factor: -25, offset: -25}
