texanim: 1
motions: [fbm]
