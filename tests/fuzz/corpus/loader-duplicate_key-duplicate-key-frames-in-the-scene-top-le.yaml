texanim: 1
frames: 2
frames: 3
