texanim: 1
