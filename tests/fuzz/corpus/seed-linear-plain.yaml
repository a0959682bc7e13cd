texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - linear: {direction: [20, -40, 60], speed: -25}
