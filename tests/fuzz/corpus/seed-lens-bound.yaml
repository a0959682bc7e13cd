texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
motions:
  - lens: {center: [20, -40, 60], radius: {a: 30, b: 30, f: smoothstep}, strength: {a: -40, b: 60, f: smoothstep}}
