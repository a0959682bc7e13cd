texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - helix: {axis: [20, -40, 60], radius: 37.5, periods: -25, rise: -25, phase: -25}
