# clouds: fBm evolving in place along a periodic fourth axis, looping without a seam.
# FBm evolving in place along a periodic fourth axis, so the
# animation loops without a seam.
texanim: 1
frames: 24
size: [256, 256]
loop: true
base:
  - fbm: {scale: 2, octaves: 7, amplitude: 1.6, evolve: 3, offset: [0.3, 0.1, 0.37]}
shapes:
  - remap: {lo: 0.45, hi: 0.95, curve: smooth}
color:
  palette:
    colors: [[0.2, 0.4, 0.85], [0.5, 0.65, 0.9], [0.95, 0.95, 0.97], [1, 1, 1]]
    interp: linear
