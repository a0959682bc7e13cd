# absorption: the paper's fig. 4: only the palette of 10 colours changes, absorbed into ink.
# Only the colour palette (10 colours)
# changes over time: the colours are absorbed one after another, the warm
# end first, into a dark ink.
texanim: 1
frames: 16
size: [256, 256]
base:
  - fbm: {scale: 3, octaves: 6, amplitude: 1.4, offset: [0.2, 0.4, 0.37]}
color:
  palettes:
    palette1: [[0.1, 0.0, 0.3], [0.2, 0.1, 0.6], [0.1, 0.3, 0.8], [0.0, 0.6, 0.7], [0.1, 0.7, 0.3],
               [0.6, 0.8, 0.1], [0.9, 0.8, 0.1], [1.0, 0.5, 0.0], [0.9, 0.2, 0.1], [0.7, 0.0, 0.2]]
    palette2: [[0.02, 0.02, 0.05], [0.03, 0.03, 0.06], [0.04, 0.04, 0.07], [0.05, 0.05, 0.08], [0.06, 0.06, 0.09],
               [0.07, 0.07, 0.1], [0.08, 0.08, 0.11], [0.09, 0.09, 0.12], [0.1, 0.1, 0.13], [0.11, 0.11, 0.14]]
    between: mix
    functions: [{kind: power, p: 4}, {kind: power, p: 3.5}, {kind: power, p: 3}, {kind: power, p: 2.5},
                {kind: power, p: 2}, {kind: power, p: 1.6}, {kind: power, p: 1.3}, identity,
                {kind: power, p: 0.7}, {kind: power, p: 0.5}]
