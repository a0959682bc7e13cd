// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
// time folded: the frame at t = 0.3333333333333333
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
// texture value
#declare ta_c75 = function(ta_a1) {
  select((ta_a1-0.15),0,select((ta_a1-1.1),((((ta_a1-0.15)/max(0.9500000000000001,0.9500000000000001))*((ta_a1-0.15)/max(0.9500000000000001,0.9500000000000001)))*(3-(2*((ta_a1-0.15)/max(0.9500000000000001,0.9500000000000001))))),1))
}
#declare ta_c74 = function(ta_a1, ta_a2, ta_a3) {
  ta_c75((0.9*((((abs(ta_sn0(ta_a1,ta_a2,ta_a3,0))+(0.5*abs(ta_sn0((ta_a1*2),(ta_a2*2),(ta_a3*2),1))))+(0.25*abs(ta_sn0((ta_a1*4),(ta_a2*4),(ta_a3*4),2))))+(0.125*abs(ta_sn0((ta_a1*8),(ta_a2*8),(ta_a3*8),3))))+(0.0625*abs(ta_sn0((ta_a1*16),(ta_a2*16),(ta_a3*16),4))))))
}
#declare ta_c73 = function(ta_a1, ta_a2, ta_a3, ta_a4) {
  ta_c74(((((ta_a1+(-0.22499999999999995))+ta_a4)*2.5)+0.1),
  ((((ta_a2+(-0.39999999999999997))+ta_a4)*2.5)+0.2),
  ((((ta_a3+0.1299038105676658)+ta_a4)*2.5)+0.37))
}
#declare ta_c72 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c73(ta_a1,
  ta_a3,
  ta_a5,
  (((abs(ta_sn0(ta_a2,ta_a4,ta_a6,0))+(0.5*abs(ta_sn0((ta_a2*2),(ta_a4*2),(ta_a6*2),1))))+(0.25*abs(ta_sn0((ta_a2*4),(ta_a4*4),(ta_a6*4),2))))*0.12))
}
#declare ta_value = function(x, y, z) {
  ta_c72(x,
  ((x+(-0.22499999999999995))*2),
  y,
  ((y+(-0.39999999999999997))*2),
  z,
  ((z+0.1299038105676658)*2))
}
// colour channel
#declare ta_c78 = function(ta_a1, ta_a2) {
  select((ta_a2-1),(((((((-0.05499999999999999)*(ta_a1-ta_a2))+0.16999999999999998)*(ta_a1-ta_a2))+0.115)*(ta_a1-ta_a2))+0.02),select((ta_a2-2),(((((((-0.0749999999999999)*(ta_a1-ta_a2))+0.13499999999999995)*(ta_a1-ta_a2))+0.29)*(ta_a1-ta_a2))+0.25),(((((((-0.14500000000000018)*(ta_a1-ta_a2))+0.13000000000000006)*(ta_a1-ta_a2))+0.335)*(ta_a1-ta_a2))+0.6)))
}
#declare ta_c77 = function(ta_a1) {
  ta_c78(ta_a1,
  min(floor(ta_a1),2))
}
#declare ta_c76 = function(ta_a1) {
  ta_c77((3*min(max(ta_a1,0),1)))
}
#declare ta_r = function(x, y, z) {
  ta_c76(ta_value(x,y,z))
}
#declare ta_g = function(x, y, z) { ta_r(x, y, z) }
// colour channel
#declare ta_c81 = function(ta_a1, ta_a2) {
  select((ta_a2-1),(((((((-0.08000000000000002)*(ta_a1-ta_a2))+0.20500000000000002)*(ta_a1-ta_a2))+0.125)*(ta_a1-ta_a2))+0.03),select((ta_a2-2),(((((((-0.04999999999999993)*(ta_a1-ta_a2))+0.09499999999999997)*(ta_a1-ta_a2))+0.295)*(ta_a1-ta_a2))+0.28),(((((((-0.15999999999999992)*(ta_a1-ta_a2))+0.15499999999999992)*(ta_a1-ta_a2))+0.33499999999999996)*(ta_a1-ta_a2))+0.62)))
}
#declare ta_c80 = function(ta_a1) {
  ta_c81(ta_a1,
  min(floor(ta_a1),2))
}
#declare ta_c79 = function(ta_a1) {
  ta_c80((3*min(max(ta_a1,0),1)))
}
#declare ta_b = function(x, y, z) {
  ta_c79(ta_value(x,y,z))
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
background { rgb <0, 0, 0> }
camera {
  orthographic
  location <0, 0, 4>
  direction <0, 0, -1>
  right <2, 0, 0>
  up <0, 2, 0>
}
plane {
  z, 0
  texture {
    pigment { ta_pigment }
    finish { ambient 1 diffuse 0 }
  }
}
