# a valid scene: one 256x256 frame (the full-disk and not-a-directory cases)
texanim: 1
frames: 1
size: [256, 256]
base: fbm
