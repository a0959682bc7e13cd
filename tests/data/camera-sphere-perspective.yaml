# Render test (tests/render.sh): an unlit sphere in a wide perspective view
# on a coloured background, in a portrait frame.
texanim: 1
frames: 4
size: [48, 64]
camera: {type: sphere, projection: perspective, fov: 50, distance: 3, radius: 1.2,
         background: [0.05, 0.1, 0.2]}
motions:
  - helix: {}
base:
  - noise: {scale: 4}
color:
  palette: {colors: [[0, 0, 0], [0.2, 0.6, 0.3], [1, 1, 0.8]]}
