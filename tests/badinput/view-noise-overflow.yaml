texanim: 1
view: {x: [-1e300, 1e300], z: 1e308}
base: fbm
