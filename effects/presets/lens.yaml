# lens: the paper's fig. 2: a wide-angle lens that strengthens over marble.
# A circular attractor/repulsor that strengthens
# over time (the paper's code: away = P - centre, doubled inside the
# radius, P2 = P + ntime*away), giving a wide-angle objective effect on a
# marble texture.
texanim: 1
frames: 16
size: [256, 256]
motions:
  - lens: {center: [0, 0, 0], radius: 0.5, strength: 1}
base:
  - marble: {direction: [1, 0.3, 0], frequency: 5, turbulence: 0.5, scale: 1.2, octaves: 4, offset: [0, 0, 0.37]}
color:
  palette:
    colors: [[0.05, 0.05, 0.12], [0.3, 0.35, 0.6], [0.85, 0.85, 0.8], [0.95, 0.75, 0.4]]
