texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - spiral: {axis: [20, -40, 60], center: [20, -40, 60], turns: -25, radius: 37.5, drift: -2.5}
