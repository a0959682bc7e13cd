texanim: 1
base:
  - wood: {axis: [0, 0, 0]}
