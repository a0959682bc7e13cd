texanim: 1
frames: abc
