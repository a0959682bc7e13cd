texanim: 1
frames: 4
loop: true
base:
  - flame: {base: -25, height: 37.5006, width: 37.5, center: -25, amplitude: 6, scale: 37.5, stretch: 37.5062, offset: [20, -40, 60], octaves: 6, seed: 0, evolve: 37.5, anchored: false, weight: -4}
