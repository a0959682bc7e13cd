texanim: 1
color: qqqqqqq
