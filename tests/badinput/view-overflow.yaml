texanim: 1
view: {x: [-1e308, 1e308]}
base: fbm
