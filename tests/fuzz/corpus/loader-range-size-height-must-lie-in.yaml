texanim: 1
size: [16, 100000]
