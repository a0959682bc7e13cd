texanim: 1
- 3
