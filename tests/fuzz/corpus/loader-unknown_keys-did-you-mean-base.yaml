texanim: 1
bsae: []
