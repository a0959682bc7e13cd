texanim: 1
camera:
  fov: 20
  lit: true
  fov: 30
