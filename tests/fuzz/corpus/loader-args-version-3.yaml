texanim: 3
