texanim: 1
camera: {projection: perspective, distance: 1e-5}
base: fbm
