texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
motions:
  - perturb: {noise: turbulence, amplitude: {a: -40, b: 60, f: smoothstep}, frequency: {a: 30, b: 30, f: smoothstep}, offset: [20, -40, 60], octaves: {a: 4.8, b: 4.8, f: smoothstep}, seed: -50, evolve: {a: 30, b: 30, f: smoothstep}}
