texanim: 1
base: [fbm, fbm, fbm, fbm, fbm, fbm, fbm, fbm, fbm]
