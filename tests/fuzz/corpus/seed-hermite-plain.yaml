texanim: 1
frames: 4
loop: true
base: fbm
color:
  - hermite: {colors: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], tension: 1.5}
