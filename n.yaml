texanim: 1
base: noise
