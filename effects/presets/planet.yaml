# planet: the paper's fig. 3: a fractal planet whose coastlines reshape.
# A fractal terrain whose amplitude multiplier
# (the gain per octave) grows as 0.5 + 0.2*ntime, so coastlines reshape and
# islands appear, while the altitude is evened out by 1 - ntime^2/2.
texanim: 1
frames: 16
size: [256, 256]
camera: {type: sphere, projection: orthographic, radius: 1, lit: true, light: [-1, 1, 1], ambient: 0.15}
base:
  - terrain:
      scale: 1.5
      octaves: 8
      lacunarity: 2
      gain: {a: 0.5, b: 0.2, f: identity}
      altitude: {a: 2.5, b: -1.25, f: {kind: power, p: 2}}   # 2.5 * (1 - ntime^2/2)
      offset: [0.3, 0.1, 0.7]
color:
  palette:
    colors: [[0.01, 0.02, 0.15], [0.01, 0.06, 0.3], [0.02, 0.15, 0.45], [0.08, 0.35, 0.6], [0.76, 0.7, 0.45],
             [0.15, 0.45, 0.1], [0.05, 0.28, 0.05], [0.4, 0.3, 0.2], [0.95, 0.95, 0.95]]
    interp: linear
