texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - lens: {center: [20, -40, 60], radius: 37.5, strength: -25}
