texanim: 1
frames: 4
color: palette
