texanim: 1
frames: &n 3
size: [64, 64]
base:
  - fbm: &p {scale: 2}
  - noise: {scale: 3}
