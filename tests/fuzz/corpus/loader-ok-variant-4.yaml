texanim: 1
base:
  - fbm:
  - 'fbm': {}
motions: []
shapes:
