texanim: 1
base:
  - fÿbm
