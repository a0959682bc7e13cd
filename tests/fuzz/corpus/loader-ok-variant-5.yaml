texanim: 1
base: [{fbm: {"scale": 0x10, weight: -1e-1}}]
