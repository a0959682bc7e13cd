texanim: 1
zzzz: 1
