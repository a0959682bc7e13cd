texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base:
  - noise: {scale: {a: 30, b: 30, f: smoothstep}, offset: [20, -40, 60], seed: -50, evolve: {a: 30, b: 30, f: smoothstep}, weight: {a: -6.4, b: 9.6, f: {kind: power, p: 2}}}
