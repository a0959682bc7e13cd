texanim: 1
---
texanim: 1
