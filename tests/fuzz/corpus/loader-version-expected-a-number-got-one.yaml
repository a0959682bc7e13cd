texanim: one
