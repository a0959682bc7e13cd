texanim: 1
camera:
  ambient: 1.5
