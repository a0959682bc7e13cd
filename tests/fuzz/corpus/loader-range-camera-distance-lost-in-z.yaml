texanim: 1
view: {z: 1e17}
camera: {projection: perspective}
base: fbm
