texanim: 1
frames: 4
loop: true
base:
  - wood: {axis: [20, -40, 60], center: [20, -40, 60], rings: 37.5, turbulence: 6, scale: 37.5, offset: [20, -40, 60], seed: 0, phase: -25, profile: sine, weight: -4}
