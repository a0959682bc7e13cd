texanim: 1
view: {z: -3}
camera: {type: sphere}
base: fbm
