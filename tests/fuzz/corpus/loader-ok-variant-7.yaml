%YAML 1.2
---
texanim: 1
...
