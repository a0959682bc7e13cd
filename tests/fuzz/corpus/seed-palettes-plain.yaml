texanim: 1
frames: 4
loop: true
base: fbm
color:
  - palettes: {palette1: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], palette2: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], palette3: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], palette4: [[0, 0.5, 0.25], [0.5, 0.5, 0.25], [1, 0.5, 0.25]], between: mix, interp: catmull-rom, weights: [0.2, 0.5, 0.9], functions: [smoothstep, {kind: piecewise, points: [[0, 0], [0.25, 0.75], [1, 1]]}, ease-in]}
