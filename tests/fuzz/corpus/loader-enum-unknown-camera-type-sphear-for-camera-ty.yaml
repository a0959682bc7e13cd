texanim: 1
camera: {type: sphear}
