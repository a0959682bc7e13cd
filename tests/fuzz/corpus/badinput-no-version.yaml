frames: 2
base: fbm
