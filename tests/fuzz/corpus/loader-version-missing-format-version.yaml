frames: 2
