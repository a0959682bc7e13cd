texanim: 1
frames: &unused 3
