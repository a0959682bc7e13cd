texanim: 1
frames: 4
loop: true
base:
  - marble: {direction: [20, -40, 60], frequency: 37.5, turbulence: 6, scale: 37.5, offset: [20, -40, 60], octaves: 6, seed: 0, phase: -25, weight: -4}
