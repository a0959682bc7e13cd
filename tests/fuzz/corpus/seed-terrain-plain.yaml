texanim: 1
frames: 4
loop: true
base:
  - terrain: {scale: 37.5, offset: [20, -40, 60], octaves: 6, lacunarity: 3.625, gain: 0.375, altitude: 6, sea_level: -4, seed: 0, weight: -4}
