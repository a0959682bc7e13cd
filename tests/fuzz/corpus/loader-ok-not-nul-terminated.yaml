texanim: 1
frames: 5