# whirlpool: a vortex drawing the water in, fastest near its axis.
# A vortex whose angular speed falls off with the distance from
# its axis, drawing the water in.
texanim: 1
frames: 16
size: [256, 256]
motions:
  - spiral: {axis: [0, 0, 1], center: [0, 0, 0], turns: 1.5, radius: 0.45, drift: 0.3}
base:
  - marble: {direction: [1, 0, 0], frequency: 6, turbulence: 0.8, scale: 2, octaves: 4, offset: [0, 0, 0.37]}
color:
  palette:
    colors: [[0.0, 0.05, 0.15], [0.0, 0.2, 0.4], [0.1, 0.45, 0.6], [0.6, 0.85, 0.9], [0.95, 1, 1]]
