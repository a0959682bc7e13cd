frames: 2
texanim: 1.5
