texanim: 1
loop: 0
camera: {lit: 1, type: "plane"}
