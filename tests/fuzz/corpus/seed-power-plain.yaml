texanim: 1
frames: 4
loop: true
base: fbm
shapes:
  - power: {exponent: 37.5006}
