# ripples: caustic-like light on water, evolving in place and looping.
# Caustic-like light on water: sharp bright ridges of turbulence
# that evolve in place and loop seamlessly.
texanim: 1
frames: 24
size: [256, 256]
loop: true
motions:
  - perturb: {noise: vector, amplitude: 0.08, frequency: 1.5, evolve: 2}
base:
  - turbulence: {scale: 3, octaves: 2, amplitude: 1.3, evolve: 3, offset: [0, 0, 0.37]}
shapes:
  - remap: {lo: 0, hi: 0.6, curve: linear}
  - power: {exponent: 0.35}
color:
  palette:
    colors: [[0.9, 1, 1], [0.3, 0.7, 0.85], [0.02, 0.25, 0.45]]
