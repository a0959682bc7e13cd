texanim: 1
base:
  - fbm:
      scale: '''''''''''''''*'
