texanim: 1
frames: !!int 3
