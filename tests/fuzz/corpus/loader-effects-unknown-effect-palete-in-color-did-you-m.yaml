texanim: 1
color: {palete: {}}
