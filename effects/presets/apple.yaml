# apple: the paper's fig. 5: an apple ripening from green through yellow to red.
# Ripening by linear interpolation between
# palettes of four colours: green, then yellow, then red.
texanim: 1
frames: 16
size: [256, 256]
camera: {type: sphere, projection: perspective, fov: 35, distance: 4, radius: 1, lit: true, light: [-1, 1, 1.5], ambient: 0.2}
base:
  - fbm: {scale: 2.5, octaves: 5, amplitude: 1.2, offset: [0.5, 0.2, 0.37]}
  - marble: {direction: [0, 1, 0], frequency: 14, turbulence: 0.3, scale: 3, weight: 0.3, offset: [0, 0, 0.11]}
shapes:
  - scale: {factor: 0.77, offset: 0}
color:
  palettes:
    palette1: [[0.15, 0.35, 0.05], [0.3, 0.55, 0.1], [0.45, 0.7, 0.15], [0.6, 0.8, 0.3]]
    palette2: [[0.5, 0.45, 0.05], [0.75, 0.65, 0.1], [0.85, 0.75, 0.2], [0.9, 0.85, 0.4]]
    palette3: [[0.35, 0.02, 0.02], [0.6, 0.05, 0.03], [0.8, 0.15, 0.05], [0.9, 0.45, 0.2]]
    between: mix
    interp: linear
