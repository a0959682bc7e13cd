texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - perturb: {noise: noise, amplitude: -25, frequency: 37.5, offset: [20, -40, 60], octaves: 6, seed: 0, evolve: 37.5}
