texanim: 1
color:
  palette: {interp: linaer}
