texanim: 1
frames: *nowhere
