texanim: 1
frames: 4
loop: true
base:
  - turbulence: {scale: 37.5, offset: [20, -40, 60], octaves: 6, lacunarity: 3.625, gain: 0.375, amplitude: 6, seed: 0, evolve: 37.5, weight: -4}
