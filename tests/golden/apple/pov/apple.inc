// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
#ifndef (ntime) #declare ntime = 0; #end
// exact signed 3-D noise (lib/noise_tmpl.h): function(x, y, z, 289 + seed)
#declare ta_n71 = function(ta_a0, ta_a1, ta_a2) {
  (0.96*(ta_a1+(ta_a0*(ta_a2-ta_a1))))
}
#declare ta_n70 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n71(ta_a1,(ta_a2+(ta_a0*(ta_a3-ta_a2))),(ta_a4+(ta_a0*(ta_a5-ta_a4))))
}
#declare ta_n69 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n70(ta_a1,ta_a2,(ta_a3+(ta_a0*(ta_a4-ta_a3))),(ta_a5+(ta_a0*(ta_a6-ta_a5))),(ta_a7+(ta_a0*(ta_a8-ta_a7))),(ta_a9+(ta_a0*(ta_a10-ta_a9))))
}
#declare ta_n68 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n69((((ta_a0*ta_a0)*ta_a0)*((ta_a0*((ta_a0*6)-15))+10)),(((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),(((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),
  select((ta_a3-7),select((ta_a3-3),select((ta_a3-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a3-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a3-11),select((ta_a3-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a3-13),(ta_a0+ta_a1),((-ta_a1)+ta_a2),select((ta_a3-15),((-ta_a0)+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a4-7),select((ta_a4-3),select((ta_a4-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a4-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a4-11),select((ta_a4-9),(ta_a1+ta_a2),((-ta_a1)+ta_a2),(ta_a1-ta_a2)),((-ta_a1)-ta_a2),select((ta_a4-13),((ta_a0-1)+ta_a1),((-ta_a1)+ta_a2),select((ta_a4-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-ta_a2))))),
  select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a5-5),(ta_a0+ta_a2),((-ta_a0)+ta_a2),(ta_a0-ta_a2))),((-ta_a0)-ta_a2),select((ta_a5-11),select((ta_a5-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a5-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a5-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a6-5),((ta_a0-1)+ta_a2),((-(ta_a0-1))+ta_a2),((ta_a0-1)-ta_a2))),((-(ta_a0-1))-ta_a2),select((ta_a6-11),select((ta_a6-9),((ta_a1-1)+ta_a2),((-(ta_a1-1))+ta_a2),((ta_a1-1)-ta_a2)),((-(ta_a1-1))-ta_a2),select((ta_a6-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+ta_a2),select((ta_a6-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-ta_a2))))),
  select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),(ta_a0+ta_a1),((-ta_a0)+ta_a1),(ta_a0-ta_a1)),((-ta_a0)-ta_a1),select((ta_a7-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a7-11),select((ta_a7-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a7-13),(ta_a0+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a7-15),((-ta_a0)+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),((ta_a0-1)+ta_a1),((-(ta_a0-1))+ta_a1),((ta_a0-1)-ta_a1)),((-(ta_a0-1))-ta_a1),select((ta_a8-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a8-11),select((ta_a8-9),(ta_a1+(ta_a2-1)),((-ta_a1)+(ta_a2-1)),(ta_a1-(ta_a2-1))),((-ta_a1)-(ta_a2-1)),select((ta_a8-13),((ta_a0-1)+ta_a1),((-ta_a1)+(ta_a2-1)),select((ta_a8-15),((-(ta_a0-1))+ta_a1),((-ta_a1)-(ta_a2-1)))))),
  select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),(ta_a0+(ta_a1-1)),((-ta_a0)+(ta_a1-1)),(ta_a0-(ta_a1-1))),((-ta_a0)-(ta_a1-1)),select((ta_a9-5),(ta_a0+(ta_a2-1)),((-ta_a0)+(ta_a2-1)),(ta_a0-(ta_a2-1)))),((-ta_a0)-(ta_a2-1)),select((ta_a9-11),select((ta_a9-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a9-13),(ta_a0+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a9-15),((-ta_a0)+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))),
  select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),((ta_a0-1)+(ta_a1-1)),((-(ta_a0-1))+(ta_a1-1)),((ta_a0-1)-(ta_a1-1))),((-(ta_a0-1))-(ta_a1-1)),select((ta_a10-5),((ta_a0-1)+(ta_a2-1)),((-(ta_a0-1))+(ta_a2-1)),((ta_a0-1)-(ta_a2-1)))),((-(ta_a0-1))-(ta_a2-1)),select((ta_a10-11),select((ta_a10-9),((ta_a1-1)+(ta_a2-1)),((-(ta_a1-1))+(ta_a2-1)),((ta_a1-1)-(ta_a2-1))),((-(ta_a1-1))-(ta_a2-1)),select((ta_a10-13),((ta_a0-1)+(ta_a1-1)),((-(ta_a1-1))+(ta_a2-1)),select((ta_a10-15),((-(ta_a0-1))+(ta_a1-1)),((-(ta_a1-1))-(ta_a2-1)))))))
}
#declare ta_n67 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_n68(ta_a0,ta_a1,ta_a2,mod(mod((((34*ta_a3)+10)*ta_a3),289),16),mod(mod((((34*ta_a5)+10)*ta_a5),289),16),mod(mod((((34*ta_a4)+10)*ta_a4),289),16),mod(mod((((34*ta_a6)+10)*ta_a6),289),16),mod(mod((((34*ta_a3)+44)*(ta_a3+1)),289),16),mod(mod((((34*ta_a5)+44)*(ta_a5+1)),289),16),mod(mod((((34*ta_a4)+44)*(ta_a4+1)),289),16),mod(mod((((34*ta_a6)+44)*(ta_a6+1)),289),16))
}
#declare ta_n66 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n67(ta_a0,ta_a1,ta_a2,(mod((((34*ta_a4)+10)*ta_a4),289)+ta_a3),(mod((((34*ta_a4)+44)*(ta_a4+1)),289)+ta_a3),(mod((((34*ta_a5)+10)*ta_a5),289)+ta_a3),(mod((((34*ta_a5)+44)*(ta_a5+1)),289)+ta_a3))
}
#declare ta_n65 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n66(ta_a0,ta_a1,ta_a2,ta_a5,(mod((((34*ta_a3)+10)*ta_a3),289)+ta_a4),(mod((((34*ta_a3)+44)*(ta_a3+1)),289)+ta_a4))
}
#declare ta_sn64 = function(ta_a0, ta_a1, ta_a2, ta_a3) {
  ta_n65((ta_a0-floor(ta_a0)),(ta_a1-floor(ta_a1)),(ta_a2-floor(ta_a2)),mod((floor(mod(ta_a0,289))+ta_a3),289),mod((floor(mod(ta_a1,289))+ta_a3),289),mod((floor(mod(ta_a2,289))+ta_a3),289))
}
// fbm, seed 0
#declare ta_fb72 = function(ta_a0, ta_a1, ta_a2) {
  (((((ta_sn64(ta_a0,ta_a1,ta_a2,289))
  +(0.5*ta_sn64((ta_a0*2),(ta_a1*2),(ta_a2*2),290)))
  +(0.25*ta_sn64((ta_a0*4),(ta_a1*4),(ta_a2*4),291)))
  +(0.125*ta_sn64((ta_a0*8),(ta_a1*8),(ta_a2*8),292)))
  +(0.0625*ta_sn64((ta_a0*16),(ta_a1*16),(ta_a2*16),293)))
}
// turbulence, seed 0
#declare ta_fb73 = function(ta_a0, ta_a1, ta_a2) {
  ((((abs(ta_sn64(ta_a0,ta_a1,ta_a2,289)))
  +(0.5*abs(ta_sn64((ta_a0*2),(ta_a1*2),(ta_a2*2),290))))
  +(0.25*abs(ta_sn64((ta_a0*4),(ta_a1*4),(ta_a2*4),291))))
  +(0.125*abs(ta_sn64((ta_a0*8),(ta_a1*8),(ta_a2*8),292))))
}
#declare ta_u74 = max(ntime,0);
#declare ta_u75 = min(ta_u74,1);
#declare ta_u76 = (ta_u75*2);
#declare ta_u77 = floor(ta_u76);
#declare ta_u78 = max(ta_u77,0);
#declare ta_u79 = min(ta_u78,1);
#declare ta_u80 = (ta_u79-0.5);
#declare ta_u81 = select(ta_u80,0.15,0.5);
#declare ta_u82 = select(ta_u80,0.35,0.45);
#declare ta_u83 = select(ta_u80,0.5,0.35);
#declare ta_u84 = select(ta_u80,0.45,0.02);
#declare ta_u85 = select(ta_u80,0.05,0.02);
#declare ta_u86 = (ta_u76-ta_u79);
#declare ta_u87 = (ta_u83*ta_u86);
#declare ta_u88 = (1-ta_u86);
#declare ta_u89 = (ta_u81*ta_u88);
#declare ta_u90 = (ta_u89+ta_u87);
#declare ta_u91 = (ta_u84*ta_u86);
#declare ta_u92 = (ta_u82*ta_u88);
#declare ta_u93 = (ta_u92+ta_u91);
#declare ta_u94 = (ta_u85*ta_u86);
#declare ta_u95 = (0.05*ta_u88);
#declare ta_u96 = (ta_u95+ta_u94);
#declare ta_u97 = select(ta_u80,0.3,0.75);
#declare ta_u98 = select(ta_u80,0.55,0.65);
#declare ta_u99 = select(ta_u80,0.75,0.6);
#declare ta_u100 = select(ta_u80,0.65,0.05);
#declare ta_u101 = select(ta_u80,0.1,0.03);
#declare ta_u102 = (ta_u99*ta_u86);
#declare ta_u103 = (ta_u97*ta_u88);
#declare ta_u104 = (ta_u103+ta_u102);
#declare ta_u105 = (ta_u100*ta_u86);
#declare ta_u106 = (ta_u98*ta_u88);
#declare ta_u107 = (ta_u106+ta_u105);
#declare ta_u108 = (ta_u101*ta_u86);
#declare ta_u109 = (0.1*ta_u88);
#declare ta_u110 = (ta_u109+ta_u108);
#declare ta_u111 = select(ta_u80,0.45,0.85);
#declare ta_u112 = select(ta_u80,0.7,0.75);
#declare ta_u113 = select(ta_u80,0.15,0.2);
#declare ta_u114 = select(ta_u80,0.85,0.8);
#declare ta_u115 = select(ta_u80,0.75,0.15);
#declare ta_u116 = select(ta_u80,0.2,0.05);
#declare ta_u117 = (ta_u114*ta_u86);
#declare ta_u118 = (ta_u111*ta_u88);
#declare ta_u119 = (ta_u118+ta_u117);
#declare ta_u120 = (ta_u115*ta_u86);
#declare ta_u121 = (ta_u112*ta_u88);
#declare ta_u122 = (ta_u121+ta_u120);
#declare ta_u123 = (ta_u116*ta_u86);
#declare ta_u124 = (ta_u113*ta_u88);
#declare ta_u125 = (ta_u124+ta_u123);
#declare ta_u126 = select(ta_u80,0.6,0.9);
#declare ta_u127 = select(ta_u80,0.8,0.85);
#declare ta_u128 = select(ta_u80,0.3,0.4);
#declare ta_u129 = select(ta_u80,0.85,0.45);
#declare ta_u130 = select(ta_u80,0.4,0.2);
#declare ta_u131 = (0.9*ta_u86);
#declare ta_u132 = (ta_u126*ta_u88);
#declare ta_u133 = (ta_u132+ta_u131);
#declare ta_u134 = (ta_u129*ta_u86);
#declare ta_u135 = (ta_u127*ta_u88);
#declare ta_u136 = (ta_u135+ta_u134);
#declare ta_u137 = (ta_u130*ta_u86);
#declare ta_u138 = (ta_u128*ta_u88);
#declare ta_u139 = (ta_u138+ta_u137);
#declare ta_u140 = (-ta_u90);
#declare ta_u141 = (ta_u140+ta_u104);
#declare ta_u142 = (-ta_u104);
#declare ta_u143 = (ta_u142+ta_u119);
#declare ta_u144 = (-ta_u119);
#declare ta_u145 = (ta_u144+ta_u133);
#declare ta_u146 = (-ta_u93);
#declare ta_u147 = (ta_u146+ta_u107);
#declare ta_u148 = (-ta_u107);
#declare ta_u149 = (ta_u148+ta_u122);
#declare ta_u150 = (-ta_u122);
#declare ta_u151 = (ta_u150+ta_u136);
#declare ta_u152 = (-ta_u96);
#declare ta_u153 = (ta_u152+ta_u110);
#declare ta_u154 = (-ta_u110);
#declare ta_u155 = (ta_u154+ta_u125);
#declare ta_u156 = (-ta_u125);
#declare ta_u157 = (ta_u156+ta_u139);
// texture value
#declare ta_value = function(x, y, z) {
  (0.77*((0.5+(0.6*ta_fb72(((x*2.5)+0.5),((y*2.5)+0.2),((z*2.5)+0.37))))+(0.3*(0.5+(0.5*sin(min(max((14*((((x*0)+y)+(z*0))+(0.3*ta_fb73((x*3),(y*3),((z*3)+0.11))))),(-1e+15)),1e+15)))))))
}
// colour channel
#declare ta_c160 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((ta_u141*ta_a1)+ta_u90),select((ta_a0-2),((ta_u143*ta_a1)+ta_u104),((ta_u145*ta_a1)+ta_u119)))
}
#declare ta_c159 = function(ta_a0, ta_a1) {
  ta_c160(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c158 = function(ta_a0) {
  ta_c159(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_r = function(x, y, z) {
  ta_c158((3*min(max((0.77*((0.5+(0.6*ta_fb72(((x*2.5)+0.5),((y*2.5)+0.2),((z*2.5)+0.37))))+(0.3*(0.5+(0.5*sin(min(max((14*((((x*0)+y)+(z*0))+(0.3*ta_fb73((x*3),(y*3),((z*3)+0.11))))),(-1e+15)),1e+15))))))),0),1)))
}
// colour channel
#declare ta_c163 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((ta_u147*ta_a1)+ta_u93),select((ta_a0-2),((ta_u149*ta_a1)+ta_u107),((ta_u151*ta_a1)+ta_u122)))
}
#declare ta_c162 = function(ta_a0, ta_a1) {
  ta_c163(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c161 = function(ta_a0) {
  ta_c162(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_g = function(x, y, z) {
  ta_c161((3*min(max((0.77*((0.5+(0.6*ta_fb72(((x*2.5)+0.5),((y*2.5)+0.2),((z*2.5)+0.37))))+(0.3*(0.5+(0.5*sin(min(max((14*((((x*0)+y)+(z*0))+(0.3*ta_fb73((x*3),(y*3),((z*3)+0.11))))),(-1e+15)),1e+15))))))),0),1)))
}
// colour channel
#declare ta_c166 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((ta_u153*ta_a1)+ta_u96),select((ta_a0-2),((ta_u155*ta_a1)+ta_u110),((ta_u157*ta_a1)+ta_u125)))
}
#declare ta_c165 = function(ta_a0, ta_a1) {
  ta_c166(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c164 = function(ta_a0) {
  ta_c165(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_b = function(x, y, z) {
  ta_c164((3*min(max((0.77*((0.5+(0.6*ta_fb72(((x*2.5)+0.5),((y*2.5)+0.2),((z*2.5)+0.37))))+(0.3*(0.5+(0.5*sin(min(max((14*((((x*0)+y)+(z*0))+(0.3*ta_fb73((x*3),(y*3),((z*3)+0.11))))),(-1e+15)),1e+15))))))),0),1)))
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
#declare ta_normal = normal { function { ta_value(x, y, z) } }
