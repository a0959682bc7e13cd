texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - cycloid: {axis: [20, -40, 60], periods: -25, radius_x: 37.5, radius_y: 37.5, k: -25, phase_y: -25, rise: -25}
