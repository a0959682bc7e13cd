texanim: 1
frames: 100000
size: [16384, 16384]
motions:
  - perturb: {amplitude: {a: 0.1, b: 0.1, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.1]]}}}
  - helix: {radius: 0.2, periods: 2}
  - perturb: {amplitude: {a: 0.1, b: 0.3, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.3]]}}}
  - helix: {radius: 0.4, periods: 4}
  - perturb: {amplitude: {a: 0.1, b: 0.5, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.5]]}}}
  - helix: {radius: 0.6, periods: 6}
  - perturb: {amplitude: {a: 0.1, b: 0.7, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.7]]}}}
  - helix: {radius: 0.8, periods: 8}
  - perturb: {amplitude: {a: 0.1, b: 0.9, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.9]]}}}
  - helix: {radius: 0.10, periods: 10}
  - perturb: {amplitude: {a: 0.1, b: 0.11, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.11]]}}}
  - helix: {radius: 0.12, periods: 12}
  - perturb: {amplitude: {a: 0.1, b: 0.13, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.13]]}}}
  - helix: {radius: 0.14, periods: 14}
  - perturb: {amplitude: {a: 0.1, b: 0.15, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.15]]}}}
  - helix: {radius: 0.16, periods: 16}
  - perturb: {amplitude: {a: 0.1, b: 0.17, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.17]]}}}
  - helix: {radius: 0.18, periods: 18}
  - perturb: {amplitude: {a: 0.1, b: 0.19, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.19]]}}}
  - helix: {radius: 0.20, periods: 20}
  - perturb: {amplitude: {a: 0.1, b: 0.21, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.21]]}}}
  - helix: {radius: 0.22, periods: 22}
  - perturb: {amplitude: {a: 0.1, b: 0.23, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.23]]}}}
  - helix: {radius: 0.24, periods: 24}
  - perturb: {amplitude: {a: 0.1, b: 0.25, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.25]]}}}
  - helix: {radius: 0.26, periods: 26}
  - perturb: {amplitude: {a: 0.1, b: 0.27, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.27]]}}}
  - helix: {radius: 0.28, periods: 28}
  - perturb: {amplitude: {a: 0.1, b: 0.29, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.29]]}}}
  - helix: {radius: 0.30, periods: 30}
  - perturb: {amplitude: {a: 0.1, b: 0.31, f: {kind: piecewise, points: [[0,0],[0.5,1],[1,0.31]]}}}
  - helix: {radius: 0.32, periods: 32}
base:
  - fbm: {scale: 1.5, octaves: 16, weight: {a: 0.1, b: 0.1, f: ease-in}}
  - turbulence: {scale: 2.5, octaves: 16, weight: {a: 0.1, b: 0.2, f: ease-in}}
  - terrain: {scale: 3.5, octaves: 16, weight: {a: 0.1, b: 0.3, f: ease-in}}
  - wood: {scale: 4.5, rings: 50, weight: {a: 0.1, b: 0.4, f: ease-in}}
  - marble: {scale: 5.5, octaves: 8, weight: {a: 0.1, b: 0.5, f: ease-in}}
  - flame: {scale: 6.5, octaves: 16, weight: {a: 0.1, b: 0.6, f: ease-in}}
  - noise: {scale: 7.5, weight: {a: 0.1, b: 0.7, f: ease-in}}
  - fbm: {scale: 8.5, octaves: 16, weight: {a: 0.1, b: 0.8, f: ease-in}}
shapes:
  - remap: {lo: 0.0, hi: 1.0}
  - power: {exponent: {a: 1, b: 0.2, f: smoothstep}}
  - scale: {factor: 1.2}
  - remap: {lo: 0.3, hi: 1.3}
  - power: {exponent: {a: 1, b: 0.5, f: smoothstep}}
  - scale: {factor: 1.5}
  - remap: {lo: 0.6, hi: 1.6}
  - power: {exponent: {a: 1, b: 0.8, f: smoothstep}}
  - scale: {factor: 1.8}
  - remap: {lo: 0.9, hi: 1.9}
  - power: {exponent: {a: 1, b: 0.11, f: smoothstep}}
  - scale: {factor: 1.11}
  - remap: {lo: 0.12, hi: 1.12}
  - power: {exponent: {a: 1, b: 0.14, f: smoothstep}}
  - scale: {factor: 1.14}
  - remap: {lo: 0.15, hi: 1.15}
  - power: {exponent: {a: 1, b: 0.17, f: smoothstep}}
  - scale: {factor: 1.17}
  - remap: {lo: 0.18, hi: 1.18}
  - power: {exponent: {a: 1, b: 0.20, f: smoothstep}}
  - scale: {factor: 1.20}
  - remap: {lo: 0.21, hi: 1.21}
  - power: {exponent: {a: 1, b: 0.23, f: smoothstep}}
  - scale: {factor: 1.23}
  - remap: {lo: 0.24, hi: 1.24}
  - power: {exponent: {a: 1, b: 0.26, f: smoothstep}}
  - scale: {factor: 1.26}
  - remap: {lo: 0.27, hi: 1.27}
  - power: {exponent: {a: 1, b: 0.29, f: smoothstep}}
  - scale: {factor: 1.29}
  - remap: {lo: 0.30, hi: 1.30}
  - power: {exponent: {a: 1, b: 0.32, f: smoothstep}}
color:
  palettes:
    palette1: [[0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2]]
    palette2: [[0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2], [0.4,0.5,0.2], [0.5,0.5,0.2], [0.6,0.5,0.2], [0.7,0.5,0.2], [0.8,0.5,0.2], [0.9,0.5,0.2], [0.0,0.5,0.2], [0.1,0.5,0.2], [0.2,0.5,0.2], [0.3,0.5,0.2]]
    functions: [{kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}, {kind: power, p: 2.5}, {kind: power, p: 3.5}, {kind: power, p: 4.5}, {kind: power, p: 5.5}, {kind: power, p: 6.5}, {kind: power, p: 7.5}, {kind: power, p: 8.5}, {kind: power, p: 9.5}, {kind: power, p: 1.5}]
