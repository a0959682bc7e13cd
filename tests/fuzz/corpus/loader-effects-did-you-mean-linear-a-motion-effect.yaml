texanim: 1
base: [linaer]
