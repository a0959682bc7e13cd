texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base:
  - fbm: {scale: {a: 30, b: 30, f: smoothstep}, offset: [20, -40, 60], octaves: {a: 4.8, b: 4.8, f: smoothstep}, lacunarity: {a: 3.1, b: 2.1, f: smoothstep}, gain: {a: 0.3, b: 0.3, f: smoothstep}, amplitude: {a: 4.8, b: 4.8, f: smoothstep}, seed: -50, evolve: {a: 30, b: 30, f: smoothstep}, weight: {a: -6.4, b: 9.6, f: {kind: power, p: 2}}}
