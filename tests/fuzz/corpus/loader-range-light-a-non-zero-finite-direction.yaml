# lit needs a light
texanim: 1
camera: {lit: true, light: [0, 0, 0]}
