texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
motions:
  - spiral: {axis: [20, -40, 60], center: [20, -40, 60], turns: {a: -40, b: 60, f: smoothstep}, radius: {a: 30, b: 30, f: smoothstep}, drift: {a: -4, b: 6, f: smoothstep}}
