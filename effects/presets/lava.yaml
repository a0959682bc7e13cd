# lava: slow, glowing turbulence under a dark crust, flowing and churning.
# Slow, glowing turbulence crossed by a dark crust, flowing along a
# line and churning in place.
texanim: 1
frames: 16
size: [256, 256]
motions:
  - linear: {direction: [1, 0.2, 0], speed: 0.4}
  - perturb: {noise: vector, amplitude: 0.15, frequency: 1.2, evolve: 1}
base:
  - turbulence: {scale: 2, octaves: 5, amplitude: 2.2, evolve: 1.5, offset: [0, 0, 0.37]}
color:
  palette:
    colors: [[1, 0.95, 0.5], [1, 0.55, 0.05], [0.75, 0.12, 0.0], [0.25, 0.02, 0.0], [0.05, 0.02, 0.02]]
