# comment

frames: 2
size: [4, 4]
