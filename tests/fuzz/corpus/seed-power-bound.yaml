texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
shapes:
  - power: {exponent: {a: 30.0007, b: 29.9997, f: smoothstep}}
