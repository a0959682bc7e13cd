texanim: 1
camera: 3
