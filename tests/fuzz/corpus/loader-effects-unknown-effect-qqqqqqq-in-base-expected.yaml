texanim: 1
base: [qqqqqqq]
