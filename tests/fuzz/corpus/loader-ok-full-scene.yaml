# a scene with every section
texanim: 1
frames: 24
size: [320, 200]
loop: true
view: {x: [-2, 2], y: [-1.25, 1.25], z: 0.5}
camera: {type: sphere, projection: perspective, fov: 35, distance: 5, radius: 1.5,
         lit: true, light: [-1, 1, 1], ambient: 0.2, background: [0.1, 0.1, 0.2]}
motions:
  - linear: {direction: [1, 0.5, 0], speed: 2}
  - linear: {speed: {a: 0, b: 1.5, f: smoothstep}}
base:
  - fbm: {scale: 3, offset: [0.5, 0.25, 0], octaves: 5, lacunarity: 2.5, gain: 0.6,
          seed: 7, weight: {a: 1, b: -0.5, f: {kind: power, p: 2}}}
  - fbm:
      scale: 8
      amplitude: {b: 2, f: {kind: piecewise, points: [[0, 0], [0.5, 1], [1, 0]]}}
      weight: 0.25
color:
  palette: {colors: [[0, 0, 0], [1, 0.5, 0], [1, 1, 1]], interp: linear}
