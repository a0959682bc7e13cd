texanim: 1
frames: 0
