// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
#ifndef (ntime) #declare ntime = 0; #end
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare ta_c71 = function(ta_a1, ta_a2, ta_a3) {
  (0.96*(ta_a1+(ta_a2*(ta_a3-ta_a1))))
}
#declare ta_c70 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c71((ta_a2+(ta_a3*(ta_a4-ta_a2))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a5+(ta_a3*(ta_a6-ta_a5))))
}
#declare ta_c69 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c70(ta_a2,
  (ta_a3+(ta_a4*(ta_a5-ta_a3))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a6+(ta_a4*(ta_a7-ta_a6))),
  (ta_a8+(ta_a4*(ta_a9-ta_a8))),
  (ta_a10+(ta_a4*(ta_a11-ta_a10))))
}
#declare ta_c68 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c69(ta_a3,
  ta_a4,
  select((ta_a1-7),select((ta_a1-3),select((ta_a1-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a1-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a1-11),select((ta_a1-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a1-13),(ta_a2+ta_a3),((-ta_a3)+ta_a4),select((ta_a1-15),((-ta_a2)+ta_a3),((-ta_a3)-ta_a4))))),
  (((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a5-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a5-11),select((ta_a5-9),(ta_a3+ta_a4),((-ta_a3)+ta_a4),(ta_a3-ta_a4)),((-ta_a3)-ta_a4),select((ta_a5-13),((ta_a2-1)+ta_a3),((-ta_a3)+ta_a4),select((ta_a5-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-ta_a4))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a6-5),(ta_a2+ta_a4),((-ta_a2)+ta_a4),(ta_a2-ta_a4))),((-ta_a2)-ta_a4),select((ta_a6-11),select((ta_a6-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a6-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a6-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a7-5),((ta_a2-1)+ta_a4),((-(ta_a2-1))+ta_a4),((ta_a2-1)-ta_a4))),((-(ta_a2-1))-ta_a4),select((ta_a7-11),select((ta_a7-9),((ta_a3-1)+ta_a4),((-(ta_a3-1))+ta_a4),((ta_a3-1)-ta_a4)),((-(ta_a3-1))-ta_a4),select((ta_a7-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+ta_a4),select((ta_a7-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-ta_a4))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),(ta_a2+ta_a3),((-ta_a2)+ta_a3),(ta_a2-ta_a3)),((-ta_a2)-ta_a3),select((ta_a8-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a8-11),select((ta_a8-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a8-13),(ta_a2+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a8-15),((-ta_a2)+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),((ta_a2-1)+ta_a3),((-(ta_a2-1))+ta_a3),((ta_a2-1)-ta_a3)),((-(ta_a2-1))-ta_a3),select((ta_a9-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a9-11),select((ta_a9-9),(ta_a3+(ta_a4-1)),((-ta_a3)+(ta_a4-1)),(ta_a3-(ta_a4-1))),((-ta_a3)-(ta_a4-1)),select((ta_a9-13),((ta_a2-1)+ta_a3),((-ta_a3)+(ta_a4-1)),select((ta_a9-15),((-(ta_a2-1))+ta_a3),((-ta_a3)-(ta_a4-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),(ta_a2+(ta_a3-1)),((-ta_a2)+(ta_a3-1)),(ta_a2-(ta_a3-1))),((-ta_a2)-(ta_a3-1)),select((ta_a10-5),(ta_a2+(ta_a4-1)),((-ta_a2)+(ta_a4-1)),(ta_a2-(ta_a4-1)))),((-ta_a2)-(ta_a4-1)),select((ta_a10-11),select((ta_a10-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a10-13),(ta_a2+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a10-15),((-ta_a2)+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))),
  select((ta_a11-7),select((ta_a11-3),select((ta_a11-1),((ta_a2-1)+(ta_a3-1)),((-(ta_a2-1))+(ta_a3-1)),((ta_a2-1)-(ta_a3-1))),((-(ta_a2-1))-(ta_a3-1)),select((ta_a11-5),((ta_a2-1)+(ta_a4-1)),((-(ta_a2-1))+(ta_a4-1)),((ta_a2-1)-(ta_a4-1)))),((-(ta_a2-1))-(ta_a4-1)),select((ta_a11-11),select((ta_a11-9),((ta_a3-1)+(ta_a4-1)),((-(ta_a3-1))+(ta_a4-1)),((ta_a3-1)-(ta_a4-1))),((-(ta_a3-1))-(ta_a4-1)),select((ta_a11-13),((ta_a2-1)+(ta_a3-1)),((-(ta_a3-1))+(ta_a4-1)),select((ta_a11-15),((-(ta_a2-1))+(ta_a3-1)),((-(ta_a3-1))-(ta_a4-1)))))))
}
#declare ta_c67 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7) {
  ta_c68(mod(mod((((34*ta_a1)+10)*ta_a1),289),16),
  ta_a2,
  ta_a3,
  ta_a4,
  mod(mod((((34*ta_a5)+10)*ta_a5),289),16),
  mod(mod((((34*ta_a6)+10)*ta_a6),289),16),
  mod(mod((((34*ta_a7)+10)*ta_a7),289),16),
  mod(mod((((34*ta_a1)+44)*(ta_a1+1)),289),16),
  mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),
  mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16),
  mod(mod((((34*ta_a7)+44)*(ta_a7+1)),289),16))
}
#declare ta_c66 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c67((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  (mod((((34*ta_a6)+10)*ta_a6),289)+ta_a2),
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2),
  (mod((((34*ta_a6)+44)*(ta_a6+1)),289)+ta_a2))
}
#declare ta_c65 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c66((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2))
}
#declare ta_sn0 = function(ta_a1, ta_a2, ta_a3, ta_a4) {
  ta_c65(mod((floor(ta_a1)+ta_a4),289),
  mod((floor(ta_a2)+ta_a4),289),
  mod((floor(ta_a3)+ta_a4),289),
  (ta_a1-floor(ta_a1)),
  (ta_a2-floor(ta_a2)),
  (ta_a3-floor(ta_a3)))
}
#declare ta_u72 = max(ntime,0);
#declare ta_u73 = min(ta_u72,1);
#declare ta_u74 = (ta_u73*2);
#declare ta_u75 = floor(ta_u74);
#declare ta_u76 = max(ta_u75,0);
#declare ta_u77 = min(ta_u76,1);
#declare ta_u78 = select((ta_u77-0.5),0.15,0.5);
#declare ta_u79 = (ta_u74-ta_u77);
#declare ta_u80 = (1-ta_u79);
#declare ta_u81 = (ta_u78*ta_u80);
#declare ta_u82 = select((ta_u77-0.5),0.5,0.35);
#declare ta_u83 = (ta_u82*ta_u79);
#declare ta_u84 = (ta_u81+ta_u83);
#declare ta_u85 = (-ta_u84);
#declare ta_u86 = select((ta_u77-0.5),0.3,0.75);
#declare ta_u87 = (ta_u86*ta_u80);
#declare ta_u88 = select((ta_u77-0.5),0.75,0.6);
#declare ta_u89 = (ta_u88*ta_u79);
#declare ta_u90 = (ta_u87+ta_u89);
#declare ta_u91 = (ta_u85+ta_u90);
#declare ta_u92 = (-ta_u90);
#declare ta_u93 = select((ta_u77-0.5),0.45,0.85);
#declare ta_u94 = (ta_u93*ta_u80);
#declare ta_u95 = select((ta_u77-0.5),0.85,0.8);
#declare ta_u96 = (ta_u95*ta_u79);
#declare ta_u97 = (ta_u94+ta_u96);
#declare ta_u98 = (ta_u92+ta_u97);
#declare ta_u99 = (-ta_u97);
#declare ta_u100 = select((ta_u77-0.5),0.6,0.9);
#declare ta_u101 = (ta_u100*ta_u80);
#declare ta_u102 = select((ta_u77-0.5),0.9,0.9);
#declare ta_u103 = (ta_u102*ta_u79);
#declare ta_u104 = (ta_u101+ta_u103);
#declare ta_u105 = (ta_u99+ta_u104);
#declare ta_u106 = select((ta_u77-0.5),0.35,0.45);
#declare ta_u107 = (ta_u106*ta_u80);
#declare ta_u108 = select((ta_u77-0.5),0.45,0.02);
#declare ta_u109 = (ta_u108*ta_u79);
#declare ta_u110 = (ta_u107+ta_u109);
#declare ta_u111 = (-ta_u110);
#declare ta_u112 = select((ta_u77-0.5),0.55,0.65);
#declare ta_u113 = (ta_u112*ta_u80);
#declare ta_u114 = select((ta_u77-0.5),0.65,0.05);
#declare ta_u115 = (ta_u114*ta_u79);
#declare ta_u116 = (ta_u113+ta_u115);
#declare ta_u117 = (ta_u111+ta_u116);
#declare ta_u118 = (-ta_u116);
#declare ta_u119 = select((ta_u77-0.5),0.7,0.75);
#declare ta_u120 = (ta_u119*ta_u80);
#declare ta_u121 = select((ta_u77-0.5),0.75,0.15);
#declare ta_u122 = (ta_u121*ta_u79);
#declare ta_u123 = (ta_u120+ta_u122);
#declare ta_u124 = (ta_u118+ta_u123);
#declare ta_u125 = (-ta_u123);
#declare ta_u126 = select((ta_u77-0.5),0.8,0.85);
#declare ta_u127 = (ta_u126*ta_u80);
#declare ta_u128 = select((ta_u77-0.5),0.85,0.45);
#declare ta_u129 = (ta_u128*ta_u79);
#declare ta_u130 = (ta_u127+ta_u129);
#declare ta_u131 = (ta_u125+ta_u130);
#declare ta_u132 = select((ta_u77-0.5),0.05,0.05);
#declare ta_u133 = (ta_u132*ta_u80);
#declare ta_u134 = select((ta_u77-0.5),0.05,0.02);
#declare ta_u135 = (ta_u134*ta_u79);
#declare ta_u136 = (ta_u133+ta_u135);
#declare ta_u137 = (-ta_u136);
#declare ta_u138 = select((ta_u77-0.5),0.1,0.1);
#declare ta_u139 = (ta_u138*ta_u80);
#declare ta_u140 = select((ta_u77-0.5),0.1,0.03);
#declare ta_u141 = (ta_u140*ta_u79);
#declare ta_u142 = (ta_u139+ta_u141);
#declare ta_u143 = (ta_u137+ta_u142);
#declare ta_u144 = (-ta_u142);
#declare ta_u145 = select((ta_u77-0.5),0.15,0.2);
#declare ta_u146 = (ta_u145*ta_u80);
#declare ta_u147 = select((ta_u77-0.5),0.2,0.05);
#declare ta_u148 = (ta_u147*ta_u79);
#declare ta_u149 = (ta_u146+ta_u148);
#declare ta_u150 = (ta_u144+ta_u149);
#declare ta_u151 = (-ta_u149);
#declare ta_u152 = select((ta_u77-0.5),0.3,0.4);
#declare ta_u153 = (ta_u152*ta_u80);
#declare ta_u154 = select((ta_u77-0.5),0.4,0.2);
#declare ta_u155 = (ta_u154*ta_u79);
#declare ta_u156 = (ta_u153+ta_u155);
#declare ta_u157 = (ta_u151+ta_u156);
// texture value
#declare ta_c158 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  (0.77*((0.5+(0.6*((((ta_sn0(ta_a2,ta_a4,ta_a5,0)+(0.5*ta_sn0((ta_a2*2),(ta_a4*2),(ta_a5*2),1)))+(0.25*ta_sn0((ta_a2*4),(ta_a4*4),(ta_a5*4),2)))+(0.125*ta_sn0((ta_a2*8),(ta_a4*8),(ta_a5*8),3)))+(0.0625*ta_sn0((ta_a2*16),(ta_a4*16),(ta_a5*16),4)))))+(0.3*(0.5+(0.5*sin(min(max((14*(ta_a3+(0.3*(((abs(ta_sn0((ta_a1*3),(ta_a3*3),ta_a6,0))+(0.5*abs(ta_sn0(((ta_a1*3)*2),((ta_a3*3)*2),(ta_a6*2),1))))+(0.25*abs(ta_sn0(((ta_a1*3)*4),((ta_a3*3)*4),(ta_a6*4),2))))+(0.125*abs(ta_sn0(((ta_a1*3)*8),((ta_a3*3)*8),(ta_a6*8),3))))))),(-1e+15)),1e+15)))))))
}
#declare ta_value = function(x, y, z) {
  ta_c158(x,
  ((x*2.5)+0.5),
  y,
  ((y*2.5)+0.2),
  ((z*2.5)+0.37),
  ((z*3)+0.11))
}
// colour channel
#declare ta_c161 = function(ta_a1, ta_a2) {
  select((ta_a2-1),((ta_u91*(ta_a1-ta_a2))+ta_u84),select((ta_a2-2),((ta_u98*(ta_a1-ta_a2))+ta_u90),((ta_u105*(ta_a1-ta_a2))+ta_u97)))
}
#declare ta_c160 = function(ta_a1) {
  ta_c161(ta_a1,
  min(floor(ta_a1),2))
}
#declare ta_c159 = function(ta_a1) {
  ta_c160((3*min(max(ta_a1,0),1)))
}
#declare ta_r = function(x, y, z) {
  ta_c159(ta_value(x,y,z))
}
// colour channel
#declare ta_c164 = function(ta_a1, ta_a2) {
  select((ta_a2-1),((ta_u117*(ta_a1-ta_a2))+ta_u110),select((ta_a2-2),((ta_u124*(ta_a1-ta_a2))+ta_u116),((ta_u131*(ta_a1-ta_a2))+ta_u123)))
}
#declare ta_c163 = function(ta_a1) {
  ta_c164(ta_a1,
  min(floor(ta_a1),2))
}
#declare ta_c162 = function(ta_a1) {
  ta_c163((3*min(max(ta_a1,0),1)))
}
#declare ta_g = function(x, y, z) {
  ta_c162(ta_value(x,y,z))
}
// colour channel
#declare ta_c167 = function(ta_a1, ta_a2) {
  select((ta_a2-1),((ta_u143*(ta_a1-ta_a2))+ta_u136),select((ta_a2-2),((ta_u150*(ta_a1-ta_a2))+ta_u142),((ta_u157*(ta_a1-ta_a2))+ta_u149)))
}
#declare ta_c166 = function(ta_a1) {
  ta_c167(ta_a1,
  min(floor(ta_a1),2))
}
#declare ta_c165 = function(ta_a1) {
  ta_c166((3*min(max(ta_a1,0),1)))
}
#declare ta_b = function(x, y, z) {
  ta_c165(ta_value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#declare ta_pigment = pigment {
  average
  pigment_map {
    [1 function { max(0, min(1, ta_r(x, y, z))) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ta_g(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ta_b(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
}
#declare ta_normal = normal { function { max(0, min(1, ta_value(x, y, z))) } }
