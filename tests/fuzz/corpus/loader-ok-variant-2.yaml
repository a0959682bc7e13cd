texanim: 1
base: fbm
color: palette
