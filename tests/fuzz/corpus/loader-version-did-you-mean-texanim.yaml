texanum: 1
