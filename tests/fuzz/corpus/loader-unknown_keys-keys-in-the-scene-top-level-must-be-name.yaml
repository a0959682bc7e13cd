texanim: 1
[a]: 1
