texanim: 1
frames: &f 3
size: [*f, 2]
