texanim: 1
base: fbm
color:
  hermite:
    colors: [[0, 0, 0], [1, 1, 1]]
    tangents: [1, 0.5, 2]
