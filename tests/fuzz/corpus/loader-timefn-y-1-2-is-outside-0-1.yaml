texanim: 1
base:
  - fbm: {weight: {f: {kind: piecewise, points: [[0, 0], [0.5, 2], [1, 1]]}}}
