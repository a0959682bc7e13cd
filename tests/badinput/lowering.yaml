texanim: 1
base: fbm
color:
  palettes:
    palette1: [[0, 0, 0], [1, 1, 1]]
    functions: [identity]
