texanim: 1
base: [&a fbm, *a, &b {noise: &c {scale: &d 2}}]
x: &e
  - &f 1
