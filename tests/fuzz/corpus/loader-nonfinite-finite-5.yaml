texanim: 1
frames: inf
