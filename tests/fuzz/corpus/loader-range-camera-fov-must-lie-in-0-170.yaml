texanim: 1
camera: {fov: 180}
