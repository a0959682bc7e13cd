# Render test (tests/render.sh): a lit sphere in an off-centre orthographic
# window with a coloured background; the light leaves part of it in shadow
# (ambient only).
texanim: 1
frames: 4
size: [64, 64]
view: {x: [-1.5, 1.0], y: [-1.2, 1.3], z: 0.2}
camera: {type: sphere, projection: orthographic, radius: 0.9, distance: 2, lit: true,
         light: [1, -0.5, 0.7], ambient: 0.3, background: [0.2, 0.1, 0.3]}
base:
  - marble: {direction: [0, 1, 0], frequency: 6, turbulence: 0.4, scale: 2}
color:
  palette: {colors: [[0.9, 0.9, 0.85], [0.3, 0.3, 0.35], [0.05, 0.05, 0.1]]}
