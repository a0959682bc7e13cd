texanim: 1
camera: {type: sphere, projection: perspective, distance: 1}
base: fbm
