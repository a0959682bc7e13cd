texanim: 1
view: {x: [1e12, 1.000001e12]}
frames: 1
size: [8, 8]
base: fbm
