texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
motions:
  - linear: {direction: [20, -40, 60], speed: {a: -40, b: 60, f: smoothstep}}
