texanim: 1
frames: 99999999999999999999
base: fbm
