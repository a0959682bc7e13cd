texanim: 1
camera: {fovv: 3}
