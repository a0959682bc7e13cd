texanim: 1
frames: 4
loop: true
base:
  - noise: {scale: 37.5, offset: [20, -40, 60], seed: 0, evolve: 37.5, weight: -4}
