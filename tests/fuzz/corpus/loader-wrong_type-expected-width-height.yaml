texanim: 1
size: [1]
