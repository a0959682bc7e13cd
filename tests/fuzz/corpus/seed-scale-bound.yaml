texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
shapes:
  - scale: {factor: {a: -40, b: 60, f: smoothstep}, offset: {a: -40, b: 60, f: smoothstep}}
