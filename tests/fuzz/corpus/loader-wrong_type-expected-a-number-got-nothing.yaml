texanim: 1
frames:
