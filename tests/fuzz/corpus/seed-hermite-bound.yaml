texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
color:
  - hermite: {colors: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], tension: {a: 1.2, b: 1.2, f: smoothstep}}
