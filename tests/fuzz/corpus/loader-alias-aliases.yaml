texanim: 1
*k : 1
