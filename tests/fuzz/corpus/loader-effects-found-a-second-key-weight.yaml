texanim: 1
base:
  - fbm:
      scale: 4
    weight: 2
