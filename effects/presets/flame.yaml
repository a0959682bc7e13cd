# flame: the paper's fig. 1: a flame whose tongues rise along a vertical cycloid.
# A flame texture whose points move along a
# vertical cycloid (three periods, as in the paper's sample) with a
# turbulent perturbation, so the tongues rise and flicker.
texanim: 1
frames: 16
size: [256, 256]
motions:
  - cycloid: {axis: [0, -1, 0], periods: 3, radius_x: 0.05, radius_y: 0.05, k: 0.2, rise: 1.5}
  - perturb: {noise: noise, amplitude: 0.05, frequency: 4}
base:
  - flame: {base: -1, height: 1.9, width: 0.55, amplitude: 0.9, scale: 3, stretch: 2, octaves: 5}
color:
  palette:
    colors: [[0, 0, 0], [0.35, 0.02, 0], [0.85, 0.18, 0.01], [1, 0.55, 0.08], [1, 0.9, 0.45], [1, 1, 0.9]]
    interp: catmull-rom
