texanim: 1
camera: {projection: ortho}
