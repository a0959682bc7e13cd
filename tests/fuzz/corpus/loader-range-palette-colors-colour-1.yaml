texanim: 1
color:
  palette: {colors: [[0, 0, 0], [2, -1, 0]]}
