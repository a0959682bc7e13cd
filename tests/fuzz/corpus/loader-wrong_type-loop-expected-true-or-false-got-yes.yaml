texanim: 1
loop: yes
