texanim: 1
frame: 3
