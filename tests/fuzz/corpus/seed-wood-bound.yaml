texanim: 1
frames: 4
loop: false
camera: {type: sphere, projection: perspective, lit: true}
base:
  - wood: {axis: [20, -40, 60], center: [20, -40, 60], rings: {a: 30, b: 30, f: smoothstep}, turbulence: {a: 4.8, b: 4.8, f: smoothstep}, scale: {a: 30, b: 30, f: smoothstep}, offset: [20, -40, 60], seed: -50, phase: {a: -40, b: 60, f: smoothstep}, profile: saw, weight: {a: -6.4, b: 9.6, f: {kind: power, p: 2}}}
