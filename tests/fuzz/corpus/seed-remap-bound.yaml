texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
shapes:
  - remap: {lo: {a: -80, b: 40, f: smoothstep}, hi: {a: 40, b: 40, f: smoothstep}, curve: smooth}
