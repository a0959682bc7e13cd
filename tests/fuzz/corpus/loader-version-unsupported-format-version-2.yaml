texanim: 2
