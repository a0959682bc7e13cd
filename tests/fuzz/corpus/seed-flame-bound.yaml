texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base:
  - flame: {base: {a: -40, b: 60, f: smoothstep}, height: {a: 30.0007, b: 29.9997, f: smoothstep}, width: {a: 30, b: 30, f: smoothstep}, center: {a: -40, b: 60, f: smoothstep}, amplitude: {a: 4.8, b: 4.8, f: smoothstep}, scale: {a: 30, b: 30, f: smoothstep}, stretch: {a: 30.007, b: 29.997, f: smoothstep}, offset: [20, -40, 60], octaves: {a: 4.8, b: 4.8, f: smoothstep}, seed: -50, evolve: {a: 30, b: 30, f: smoothstep}, anchored: true, weight: {a: -6.4, b: 9.6, f: {kind: power, p: 2}}}
