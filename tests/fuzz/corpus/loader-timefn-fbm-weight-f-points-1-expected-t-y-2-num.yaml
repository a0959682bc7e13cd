texanim: 1
base:
  - fbm: {weight: {f: {kind: piecewise, points: [[0, 0], [1]]}}}
