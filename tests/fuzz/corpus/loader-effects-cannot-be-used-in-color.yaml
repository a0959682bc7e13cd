texanim: 1
color: linear
