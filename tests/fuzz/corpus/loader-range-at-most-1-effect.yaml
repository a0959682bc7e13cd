texanim: 1
color: [palette, palette]
