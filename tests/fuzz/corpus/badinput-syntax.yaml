# a flow sequence closed by '}'
texanim: 1
base: {fbm: [1, 2}
