# smoke: turbulent smoke rising and twisting on a helix.
# Turbulent smoke rising on a helix: the points spiral down, so the
# texture rises and twists; a perturbation breaks the regular path.
texanim: 1
frames: 16
size: [256, 256]
motions:
  - helix: {axis: [0, -1, 0], radius: 0.15, periods: 1, rise: 1.2}
  - perturb: {noise: turbulence, amplitude: 0.12, frequency: 2, octaves: 3}
base:
  - turbulence: {scale: 2.5, octaves: 5, amplitude: 0.9, offset: [0.1, 0.2, 0.37]}
shapes:
  - remap: {lo: 0.15, hi: 1.1, curve: smooth}
color:
  palette:
    colors: [[0.02, 0.02, 0.03], [0.25, 0.25, 0.28], [0.6, 0.6, 0.62], [0.92, 0.92, 0.95]]
