texanim: 1
view: {x: [1, -1]}
