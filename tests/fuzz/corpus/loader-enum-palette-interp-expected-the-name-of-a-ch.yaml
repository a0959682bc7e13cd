texanim: 1
color:
  palette: {interp: [linear]}
