texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base: fbm
motions:
  - cycloid: {axis: [20, -40, 60], periods: {a: -40, b: 60, f: smoothstep}, radius_x: {a: 30, b: 30, f: smoothstep}, radius_y: {a: 30, b: 30, f: smoothstep}, k: {a: -40, b: 60, f: smoothstep}, phase_y: {a: -40, b: 60, f: smoothstep}, rise: {a: -40, b: 60, f: smoothstep}}
