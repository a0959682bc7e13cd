texanim: 1
base: fbm
color:
  palettes:
    palette1: [[0, 0, 0], [0.5, 0.5, 0.5], [1, 1, 1]]
    palette2: [[1, 0, 0], [0, 0, 1]]
