texanim: 1.0
frames: 1
size: [1, 1]
