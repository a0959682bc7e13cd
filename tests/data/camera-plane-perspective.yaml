# Render test (tests/render.sh): a lit plane seen in perspective, off the
# default plane z, with a light from below-right.
texanim: 1
frames: 4
size: [64, 48]
view: {x: [-1, 1], y: [-1, 1], z: 0.5}
camera: {type: plane, projection: perspective, fov: 60, distance: 3, lit: true,
         light: [0.3, -0.5, 1], ambient: 0.25}
motions:
  - linear: {direction: [1, 0.5, 0], speed: 0.5}
base:
  - fbm: {scale: 3, octaves: 3}
color:
  palette: {colors: [[0.1, 0.05, 0.0], [0.8, 0.4, 0.1], [1, 0.95, 0.7]]}
