texanim: 1
frames: 4
loop: true
base: fbm
motions:
  - attractor: {shape: sphere, center: [20, -40, 60], direction: [20, -40, 60], radius: 37.5, strength: -25, width: 37.5, falloff: gaussian}
