// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
// time folded: the frame at t = 0
// signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the seed mod wp
#declare ta_c73 = function(ta_a1, ta_a2, ta_a3) {
  (0.64*(ta_a1+(ta_a2*(ta_a3-ta_a1))))
}
#declare ta_c72 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_c73((ta_a2+(ta_a3*(ta_a4-ta_a2))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a5+(ta_a3*(ta_a6-ta_a5))))
}
#declare ta_c71 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11) {
  ta_c72(ta_a2,
  (ta_a3+(ta_a4*(ta_a5-ta_a3))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a6+(ta_a4*(ta_a7-ta_a6))),
  (ta_a8+(ta_a4*(ta_a9-ta_a8))),
  (ta_a10+(ta_a4*(ta_a11-ta_a10))))
}
#declare ta_c70 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13, ta_a14, ta_a15, ta_a16, ta_a17, ta_a18, ta_a19, ta_a20) {
  ta_c71(ta_a2,
  ta_a3,
  (ta_a4+(ta_a5*(ta_a6-ta_a4))),
  (((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),
  (ta_a7+(ta_a5*(ta_a8-ta_a7))),
  (ta_a9+(ta_a5*(ta_a10-ta_a9))),
  (ta_a11+(ta_a5*(ta_a12-ta_a11))),
  (ta_a13+(ta_a5*(ta_a14-ta_a13))),
  (ta_a15+(ta_a5*(ta_a16-ta_a15))),
  (ta_a17+(ta_a5*(ta_a18-ta_a17))),
  (ta_a19+(ta_a5*(ta_a20-ta_a19))))
}
#declare ta_c69 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13, ta_a14, ta_a15, ta_a16, ta_a17, ta_a18, ta_a19, ta_a20) {
  ta_c70(ta_a2,
  ta_a3,
  ta_a4,
  select((ta_a1-15),select((ta_a1-7),select((ta_a1-3),select((ta_a1-1),((ta_a2+ta_a3)+ta_a4),(((-ta_a2)+ta_a3)+ta_a4),((ta_a2-ta_a3)+ta_a4)),(((-ta_a2)-ta_a3)+ta_a4),select((ta_a1-5),((ta_a2+ta_a3)-ta_a4),(((-ta_a2)+ta_a3)-ta_a4),((ta_a2-ta_a3)-ta_a4))),(((-ta_a2)-ta_a3)-ta_a4),select((ta_a1-11),select((ta_a1-9),((ta_a5+ta_a3)+ta_a4),(((-ta_a5)+ta_a3)+ta_a4),((ta_a5-ta_a3)+ta_a4)),(((-ta_a5)-ta_a3)+ta_a4),select((ta_a1-13),((ta_a5+ta_a3)-ta_a4),(((-ta_a5)+ta_a3)-ta_a4),((ta_a5-ta_a3)-ta_a4)))),(((-ta_a5)-ta_a3)-ta_a4),select((ta_a1-23),select((ta_a1-19),select((ta_a1-17),((ta_a5+ta_a2)+ta_a4),(((-ta_a5)+ta_a2)+ta_a4),((ta_a5-ta_a2)+ta_a4)),(((-ta_a5)-ta_a2)+ta_a4),select((ta_a1-21),((ta_a5+ta_a2)-ta_a4),(((-ta_a5)+ta_a2)-ta_a4),((ta_a5-ta_a2)-ta_a4))),(((-ta_a5)-ta_a2)-ta_a4),select((ta_a1-27),select((ta_a1-25),((ta_a5+ta_a2)+ta_a3),(((-ta_a5)+ta_a2)+ta_a3),((ta_a5-ta_a2)+ta_a3)),(((-ta_a5)-ta_a2)+ta_a3),select((ta_a1-29),((ta_a5+ta_a2)-ta_a3),(((-ta_a5)+ta_a2)-ta_a3),select((ta_a1-31),((ta_a5-ta_a2)-ta_a3),(((-ta_a5)-ta_a2)-ta_a3)))))),
  (((ta_a5*ta_a5)*ta_a5)*((ta_a5*((ta_a5*6)-15))+10)),
  select((ta_a6-15),select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),((ta_a2+ta_a3)+ta_a4),(((-ta_a2)+ta_a3)+ta_a4),((ta_a2-ta_a3)+ta_a4)),(((-ta_a2)-ta_a3)+ta_a4),select((ta_a6-5),((ta_a2+ta_a3)-ta_a4),(((-ta_a2)+ta_a3)-ta_a4),((ta_a2-ta_a3)-ta_a4))),(((-ta_a2)-ta_a3)-ta_a4),select((ta_a6-11),select((ta_a6-9),(((ta_a5-1)+ta_a3)+ta_a4),(((-(ta_a5-1))+ta_a3)+ta_a4),(((ta_a5-1)-ta_a3)+ta_a4)),(((-(ta_a5-1))-ta_a3)+ta_a4),select((ta_a6-13),(((ta_a5-1)+ta_a3)-ta_a4),(((-(ta_a5-1))+ta_a3)-ta_a4),(((ta_a5-1)-ta_a3)-ta_a4)))),(((-(ta_a5-1))-ta_a3)-ta_a4),select((ta_a6-23),select((ta_a6-19),select((ta_a6-17),(((ta_a5-1)+ta_a2)+ta_a4),(((-(ta_a5-1))+ta_a2)+ta_a4),(((ta_a5-1)-ta_a2)+ta_a4)),(((-(ta_a5-1))-ta_a2)+ta_a4),select((ta_a6-21),(((ta_a5-1)+ta_a2)-ta_a4),(((-(ta_a5-1))+ta_a2)-ta_a4),(((ta_a5-1)-ta_a2)-ta_a4))),(((-(ta_a5-1))-ta_a2)-ta_a4),select((ta_a6-27),select((ta_a6-25),(((ta_a5-1)+ta_a2)+ta_a3),(((-(ta_a5-1))+ta_a2)+ta_a3),(((ta_a5-1)-ta_a2)+ta_a3)),(((-(ta_a5-1))-ta_a2)+ta_a3),select((ta_a6-29),(((ta_a5-1)+ta_a2)-ta_a3),(((-(ta_a5-1))+ta_a2)-ta_a3),select((ta_a6-31),(((ta_a5-1)-ta_a2)-ta_a3),(((-(ta_a5-1))-ta_a2)-ta_a3)))))),
  select((ta_a7-15),select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),(((ta_a2-1)+ta_a3)+ta_a4),(((-(ta_a2-1))+ta_a3)+ta_a4),(((ta_a2-1)-ta_a3)+ta_a4)),(((-(ta_a2-1))-ta_a3)+ta_a4),select((ta_a7-5),(((ta_a2-1)+ta_a3)-ta_a4),(((-(ta_a2-1))+ta_a3)-ta_a4),(((ta_a2-1)-ta_a3)-ta_a4))),(((-(ta_a2-1))-ta_a3)-ta_a4),select((ta_a7-11),select((ta_a7-9),((ta_a5+ta_a3)+ta_a4),(((-ta_a5)+ta_a3)+ta_a4),((ta_a5-ta_a3)+ta_a4)),(((-ta_a5)-ta_a3)+ta_a4),select((ta_a7-13),((ta_a5+ta_a3)-ta_a4),(((-ta_a5)+ta_a3)-ta_a4),((ta_a5-ta_a3)-ta_a4)))),(((-ta_a5)-ta_a3)-ta_a4),select((ta_a7-23),select((ta_a7-19),select((ta_a7-17),((ta_a5+(ta_a2-1))+ta_a4),(((-ta_a5)+(ta_a2-1))+ta_a4),((ta_a5-(ta_a2-1))+ta_a4)),(((-ta_a5)-(ta_a2-1))+ta_a4),select((ta_a7-21),((ta_a5+(ta_a2-1))-ta_a4),(((-ta_a5)+(ta_a2-1))-ta_a4),((ta_a5-(ta_a2-1))-ta_a4))),(((-ta_a5)-(ta_a2-1))-ta_a4),select((ta_a7-27),select((ta_a7-25),((ta_a5+(ta_a2-1))+ta_a3),(((-ta_a5)+(ta_a2-1))+ta_a3),((ta_a5-(ta_a2-1))+ta_a3)),(((-ta_a5)-(ta_a2-1))+ta_a3),select((ta_a7-29),((ta_a5+(ta_a2-1))-ta_a3),(((-ta_a5)+(ta_a2-1))-ta_a3),select((ta_a7-31),((ta_a5-(ta_a2-1))-ta_a3),(((-ta_a5)-(ta_a2-1))-ta_a3)))))),
  select((ta_a8-15),select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),(((ta_a2-1)+ta_a3)+ta_a4),(((-(ta_a2-1))+ta_a3)+ta_a4),(((ta_a2-1)-ta_a3)+ta_a4)),(((-(ta_a2-1))-ta_a3)+ta_a4),select((ta_a8-5),(((ta_a2-1)+ta_a3)-ta_a4),(((-(ta_a2-1))+ta_a3)-ta_a4),(((ta_a2-1)-ta_a3)-ta_a4))),(((-(ta_a2-1))-ta_a3)-ta_a4),select((ta_a8-11),select((ta_a8-9),(((ta_a5-1)+ta_a3)+ta_a4),(((-(ta_a5-1))+ta_a3)+ta_a4),(((ta_a5-1)-ta_a3)+ta_a4)),(((-(ta_a5-1))-ta_a3)+ta_a4),select((ta_a8-13),(((ta_a5-1)+ta_a3)-ta_a4),(((-(ta_a5-1))+ta_a3)-ta_a4),(((ta_a5-1)-ta_a3)-ta_a4)))),(((-(ta_a5-1))-ta_a3)-ta_a4),select((ta_a8-23),select((ta_a8-19),select((ta_a8-17),(((ta_a5-1)+(ta_a2-1))+ta_a4),(((-(ta_a5-1))+(ta_a2-1))+ta_a4),(((ta_a5-1)-(ta_a2-1))+ta_a4)),(((-(ta_a5-1))-(ta_a2-1))+ta_a4),select((ta_a8-21),(((ta_a5-1)+(ta_a2-1))-ta_a4),(((-(ta_a5-1))+(ta_a2-1))-ta_a4),(((ta_a5-1)-(ta_a2-1))-ta_a4))),(((-(ta_a5-1))-(ta_a2-1))-ta_a4),select((ta_a8-27),select((ta_a8-25),(((ta_a5-1)+(ta_a2-1))+ta_a3),(((-(ta_a5-1))+(ta_a2-1))+ta_a3),(((ta_a5-1)-(ta_a2-1))+ta_a3)),(((-(ta_a5-1))-(ta_a2-1))+ta_a3),select((ta_a8-29),(((ta_a5-1)+(ta_a2-1))-ta_a3),(((-(ta_a5-1))+(ta_a2-1))-ta_a3),select((ta_a8-31),(((ta_a5-1)-(ta_a2-1))-ta_a3),(((-(ta_a5-1))-(ta_a2-1))-ta_a3)))))),
  select((ta_a9-15),select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),((ta_a2+(ta_a3-1))+ta_a4),(((-ta_a2)+(ta_a3-1))+ta_a4),((ta_a2-(ta_a3-1))+ta_a4)),(((-ta_a2)-(ta_a3-1))+ta_a4),select((ta_a9-5),((ta_a2+(ta_a3-1))-ta_a4),(((-ta_a2)+(ta_a3-1))-ta_a4),((ta_a2-(ta_a3-1))-ta_a4))),(((-ta_a2)-(ta_a3-1))-ta_a4),select((ta_a9-11),select((ta_a9-9),((ta_a5+(ta_a3-1))+ta_a4),(((-ta_a5)+(ta_a3-1))+ta_a4),((ta_a5-(ta_a3-1))+ta_a4)),(((-ta_a5)-(ta_a3-1))+ta_a4),select((ta_a9-13),((ta_a5+(ta_a3-1))-ta_a4),(((-ta_a5)+(ta_a3-1))-ta_a4),((ta_a5-(ta_a3-1))-ta_a4)))),(((-ta_a5)-(ta_a3-1))-ta_a4),select((ta_a9-23),select((ta_a9-19),select((ta_a9-17),((ta_a5+ta_a2)+ta_a4),(((-ta_a5)+ta_a2)+ta_a4),((ta_a5-ta_a2)+ta_a4)),(((-ta_a5)-ta_a2)+ta_a4),select((ta_a9-21),((ta_a5+ta_a2)-ta_a4),(((-ta_a5)+ta_a2)-ta_a4),((ta_a5-ta_a2)-ta_a4))),(((-ta_a5)-ta_a2)-ta_a4),select((ta_a9-27),select((ta_a9-25),((ta_a5+ta_a2)+(ta_a3-1)),(((-ta_a5)+ta_a2)+(ta_a3-1)),((ta_a5-ta_a2)+(ta_a3-1))),(((-ta_a5)-ta_a2)+(ta_a3-1)),select((ta_a9-29),((ta_a5+ta_a2)-(ta_a3-1)),(((-ta_a5)+ta_a2)-(ta_a3-1)),select((ta_a9-31),((ta_a5-ta_a2)-(ta_a3-1)),(((-ta_a5)-ta_a2)-(ta_a3-1))))))),
  select((ta_a10-15),select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),((ta_a2+(ta_a3-1))+ta_a4),(((-ta_a2)+(ta_a3-1))+ta_a4),((ta_a2-(ta_a3-1))+ta_a4)),(((-ta_a2)-(ta_a3-1))+ta_a4),select((ta_a10-5),((ta_a2+(ta_a3-1))-ta_a4),(((-ta_a2)+(ta_a3-1))-ta_a4),((ta_a2-(ta_a3-1))-ta_a4))),(((-ta_a2)-(ta_a3-1))-ta_a4),select((ta_a10-11),select((ta_a10-9),(((ta_a5-1)+(ta_a3-1))+ta_a4),(((-(ta_a5-1))+(ta_a3-1))+ta_a4),(((ta_a5-1)-(ta_a3-1))+ta_a4)),(((-(ta_a5-1))-(ta_a3-1))+ta_a4),select((ta_a10-13),(((ta_a5-1)+(ta_a3-1))-ta_a4),(((-(ta_a5-1))+(ta_a3-1))-ta_a4),(((ta_a5-1)-(ta_a3-1))-ta_a4)))),(((-(ta_a5-1))-(ta_a3-1))-ta_a4),select((ta_a10-23),select((ta_a10-19),select((ta_a10-17),(((ta_a5-1)+ta_a2)+ta_a4),(((-(ta_a5-1))+ta_a2)+ta_a4),(((ta_a5-1)-ta_a2)+ta_a4)),(((-(ta_a5-1))-ta_a2)+ta_a4),select((ta_a10-21),(((ta_a5-1)+ta_a2)-ta_a4),(((-(ta_a5-1))+ta_a2)-ta_a4),(((ta_a5-1)-ta_a2)-ta_a4))),(((-(ta_a5-1))-ta_a2)-ta_a4),select((ta_a10-27),select((ta_a10-25),(((ta_a5-1)+ta_a2)+(ta_a3-1)),(((-(ta_a5-1))+ta_a2)+(ta_a3-1)),(((ta_a5-1)-ta_a2)+(ta_a3-1))),(((-(ta_a5-1))-ta_a2)+(ta_a3-1)),select((ta_a10-29),(((ta_a5-1)+ta_a2)-(ta_a3-1)),(((-(ta_a5-1))+ta_a2)-(ta_a3-1)),select((ta_a10-31),(((ta_a5-1)-ta_a2)-(ta_a3-1)),(((-(ta_a5-1))-ta_a2)-(ta_a3-1))))))),
  select((ta_a11-15),select((ta_a11-7),select((ta_a11-3),select((ta_a11-1),(((ta_a2-1)+(ta_a3-1))+ta_a4),(((-(ta_a2-1))+(ta_a3-1))+ta_a4),(((ta_a2-1)-(ta_a3-1))+ta_a4)),(((-(ta_a2-1))-(ta_a3-1))+ta_a4),select((ta_a11-5),(((ta_a2-1)+(ta_a3-1))-ta_a4),(((-(ta_a2-1))+(ta_a3-1))-ta_a4),(((ta_a2-1)-(ta_a3-1))-ta_a4))),(((-(ta_a2-1))-(ta_a3-1))-ta_a4),select((ta_a11-11),select((ta_a11-9),((ta_a5+(ta_a3-1))+ta_a4),(((-ta_a5)+(ta_a3-1))+ta_a4),((ta_a5-(ta_a3-1))+ta_a4)),(((-ta_a5)-(ta_a3-1))+ta_a4),select((ta_a11-13),((ta_a5+(ta_a3-1))-ta_a4),(((-ta_a5)+(ta_a3-1))-ta_a4),((ta_a5-(ta_a3-1))-ta_a4)))),(((-ta_a5)-(ta_a3-1))-ta_a4),select((ta_a11-23),select((ta_a11-19),select((ta_a11-17),((ta_a5+(ta_a2-1))+ta_a4),(((-ta_a5)+(ta_a2-1))+ta_a4),((ta_a5-(ta_a2-1))+ta_a4)),(((-ta_a5)-(ta_a2-1))+ta_a4),select((ta_a11-21),((ta_a5+(ta_a2-1))-ta_a4),(((-ta_a5)+(ta_a2-1))-ta_a4),((ta_a5-(ta_a2-1))-ta_a4))),(((-ta_a5)-(ta_a2-1))-ta_a4),select((ta_a11-27),select((ta_a11-25),((ta_a5+(ta_a2-1))+(ta_a3-1)),(((-ta_a5)+(ta_a2-1))+(ta_a3-1)),((ta_a5-(ta_a2-1))+(ta_a3-1))),(((-ta_a5)-(ta_a2-1))+(ta_a3-1)),select((ta_a11-29),((ta_a5+(ta_a2-1))-(ta_a3-1)),(((-ta_a5)+(ta_a2-1))-(ta_a3-1)),select((ta_a11-31),((ta_a5-(ta_a2-1))-(ta_a3-1)),(((-ta_a5)-(ta_a2-1))-(ta_a3-1))))))),
  select((ta_a12-15),select((ta_a12-7),select((ta_a12-3),select((ta_a12-1),(((ta_a2-1)+(ta_a3-1))+ta_a4),(((-(ta_a2-1))+(ta_a3-1))+ta_a4),(((ta_a2-1)-(ta_a3-1))+ta_a4)),(((-(ta_a2-1))-(ta_a3-1))+ta_a4),select((ta_a12-5),(((ta_a2-1)+(ta_a3-1))-ta_a4),(((-(ta_a2-1))+(ta_a3-1))-ta_a4),(((ta_a2-1)-(ta_a3-1))-ta_a4))),(((-(ta_a2-1))-(ta_a3-1))-ta_a4),select((ta_a12-11),select((ta_a12-9),(((ta_a5-1)+(ta_a3-1))+ta_a4),(((-(ta_a5-1))+(ta_a3-1))+ta_a4),(((ta_a5-1)-(ta_a3-1))+ta_a4)),(((-(ta_a5-1))-(ta_a3-1))+ta_a4),select((ta_a12-13),(((ta_a5-1)+(ta_a3-1))-ta_a4),(((-(ta_a5-1))+(ta_a3-1))-ta_a4),(((ta_a5-1)-(ta_a3-1))-ta_a4)))),(((-(ta_a5-1))-(ta_a3-1))-ta_a4),select((ta_a12-23),select((ta_a12-19),select((ta_a12-17),(((ta_a5-1)+(ta_a2-1))+ta_a4),(((-(ta_a5-1))+(ta_a2-1))+ta_a4),(((ta_a5-1)-(ta_a2-1))+ta_a4)),(((-(ta_a5-1))-(ta_a2-1))+ta_a4),select((ta_a12-21),(((ta_a5-1)+(ta_a2-1))-ta_a4),(((-(ta_a5-1))+(ta_a2-1))-ta_a4),(((ta_a5-1)-(ta_a2-1))-ta_a4))),(((-(ta_a5-1))-(ta_a2-1))-ta_a4),select((ta_a12-27),select((ta_a12-25),(((ta_a5-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a5-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a5-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a5-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a12-29),(((ta_a5-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a5-1))+(ta_a2-1))-(ta_a3-1)),select((ta_a12-31),(((ta_a5-1)-(ta_a2-1))-(ta_a3-1)),(((-(ta_a5-1))-(ta_a2-1))-(ta_a3-1))))))),
  select((ta_a13-15),select((ta_a13-7),select((ta_a13-3),select((ta_a13-1),((ta_a2+ta_a3)+(ta_a4-1)),(((-ta_a2)+ta_a3)+(ta_a4-1)),((ta_a2-ta_a3)+(ta_a4-1))),(((-ta_a2)-ta_a3)+(ta_a4-1)),select((ta_a13-5),((ta_a2+ta_a3)-(ta_a4-1)),(((-ta_a2)+ta_a3)-(ta_a4-1)),((ta_a2-ta_a3)-(ta_a4-1)))),(((-ta_a2)-ta_a3)-(ta_a4-1)),select((ta_a13-11),select((ta_a13-9),((ta_a5+ta_a3)+(ta_a4-1)),(((-ta_a5)+ta_a3)+(ta_a4-1)),((ta_a5-ta_a3)+(ta_a4-1))),(((-ta_a5)-ta_a3)+(ta_a4-1)),select((ta_a13-13),((ta_a5+ta_a3)-(ta_a4-1)),(((-ta_a5)+ta_a3)-(ta_a4-1)),((ta_a5-ta_a3)-(ta_a4-1))))),(((-ta_a5)-ta_a3)-(ta_a4-1)),select((ta_a13-23),select((ta_a13-19),select((ta_a13-17),((ta_a5+ta_a2)+(ta_a4-1)),(((-ta_a5)+ta_a2)+(ta_a4-1)),((ta_a5-ta_a2)+(ta_a4-1))),(((-ta_a5)-ta_a2)+(ta_a4-1)),select((ta_a13-21),((ta_a5+ta_a2)-(ta_a4-1)),(((-ta_a5)+ta_a2)-(ta_a4-1)),((ta_a5-ta_a2)-(ta_a4-1)))),(((-ta_a5)-ta_a2)-(ta_a4-1)),select((ta_a13-27),select((ta_a13-25),((ta_a5+ta_a2)+ta_a3),(((-ta_a5)+ta_a2)+ta_a3),((ta_a5-ta_a2)+ta_a3)),(((-ta_a5)-ta_a2)+ta_a3),select((ta_a13-29),((ta_a5+ta_a2)-ta_a3),(((-ta_a5)+ta_a2)-ta_a3),select((ta_a13-31),((ta_a5-ta_a2)-ta_a3),(((-ta_a5)-ta_a2)-ta_a3)))))),
  select((ta_a14-15),select((ta_a14-7),select((ta_a14-3),select((ta_a14-1),((ta_a2+ta_a3)+(ta_a4-1)),(((-ta_a2)+ta_a3)+(ta_a4-1)),((ta_a2-ta_a3)+(ta_a4-1))),(((-ta_a2)-ta_a3)+(ta_a4-1)),select((ta_a14-5),((ta_a2+ta_a3)-(ta_a4-1)),(((-ta_a2)+ta_a3)-(ta_a4-1)),((ta_a2-ta_a3)-(ta_a4-1)))),(((-ta_a2)-ta_a3)-(ta_a4-1)),select((ta_a14-11),select((ta_a14-9),(((ta_a5-1)+ta_a3)+(ta_a4-1)),(((-(ta_a5-1))+ta_a3)+(ta_a4-1)),(((ta_a5-1)-ta_a3)+(ta_a4-1))),(((-(ta_a5-1))-ta_a3)+(ta_a4-1)),select((ta_a14-13),(((ta_a5-1)+ta_a3)-(ta_a4-1)),(((-(ta_a5-1))+ta_a3)-(ta_a4-1)),(((ta_a5-1)-ta_a3)-(ta_a4-1))))),(((-(ta_a5-1))-ta_a3)-(ta_a4-1)),select((ta_a14-23),select((ta_a14-19),select((ta_a14-17),(((ta_a5-1)+ta_a2)+(ta_a4-1)),(((-(ta_a5-1))+ta_a2)+(ta_a4-1)),(((ta_a5-1)-ta_a2)+(ta_a4-1))),(((-(ta_a5-1))-ta_a2)+(ta_a4-1)),select((ta_a14-21),(((ta_a5-1)+ta_a2)-(ta_a4-1)),(((-(ta_a5-1))+ta_a2)-(ta_a4-1)),(((ta_a5-1)-ta_a2)-(ta_a4-1)))),(((-(ta_a5-1))-ta_a2)-(ta_a4-1)),select((ta_a14-27),select((ta_a14-25),(((ta_a5-1)+ta_a2)+ta_a3),(((-(ta_a5-1))+ta_a2)+ta_a3),(((ta_a5-1)-ta_a2)+ta_a3)),(((-(ta_a5-1))-ta_a2)+ta_a3),select((ta_a14-29),(((ta_a5-1)+ta_a2)-ta_a3),(((-(ta_a5-1))+ta_a2)-ta_a3),select((ta_a14-31),(((ta_a5-1)-ta_a2)-ta_a3),(((-(ta_a5-1))-ta_a2)-ta_a3)))))),
  select((ta_a15-15),select((ta_a15-7),select((ta_a15-3),select((ta_a15-1),(((ta_a2-1)+ta_a3)+(ta_a4-1)),(((-(ta_a2-1))+ta_a3)+(ta_a4-1)),(((ta_a2-1)-ta_a3)+(ta_a4-1))),(((-(ta_a2-1))-ta_a3)+(ta_a4-1)),select((ta_a15-5),(((ta_a2-1)+ta_a3)-(ta_a4-1)),(((-(ta_a2-1))+ta_a3)-(ta_a4-1)),(((ta_a2-1)-ta_a3)-(ta_a4-1)))),(((-(ta_a2-1))-ta_a3)-(ta_a4-1)),select((ta_a15-11),select((ta_a15-9),((ta_a5+ta_a3)+(ta_a4-1)),(((-ta_a5)+ta_a3)+(ta_a4-1)),((ta_a5-ta_a3)+(ta_a4-1))),(((-ta_a5)-ta_a3)+(ta_a4-1)),select((ta_a15-13),((ta_a5+ta_a3)-(ta_a4-1)),(((-ta_a5)+ta_a3)-(ta_a4-1)),((ta_a5-ta_a3)-(ta_a4-1))))),(((-ta_a5)-ta_a3)-(ta_a4-1)),select((ta_a15-23),select((ta_a15-19),select((ta_a15-17),((ta_a5+(ta_a2-1))+(ta_a4-1)),(((-ta_a5)+(ta_a2-1))+(ta_a4-1)),((ta_a5-(ta_a2-1))+(ta_a4-1))),(((-ta_a5)-(ta_a2-1))+(ta_a4-1)),select((ta_a15-21),((ta_a5+(ta_a2-1))-(ta_a4-1)),(((-ta_a5)+(ta_a2-1))-(ta_a4-1)),((ta_a5-(ta_a2-1))-(ta_a4-1)))),(((-ta_a5)-(ta_a2-1))-(ta_a4-1)),select((ta_a15-27),select((ta_a15-25),((ta_a5+(ta_a2-1))+ta_a3),(((-ta_a5)+(ta_a2-1))+ta_a3),((ta_a5-(ta_a2-1))+ta_a3)),(((-ta_a5)-(ta_a2-1))+ta_a3),select((ta_a15-29),((ta_a5+(ta_a2-1))-ta_a3),(((-ta_a5)+(ta_a2-1))-ta_a3),select((ta_a15-31),((ta_a5-(ta_a2-1))-ta_a3),(((-ta_a5)-(ta_a2-1))-ta_a3)))))),
  select((ta_a16-15),select((ta_a16-7),select((ta_a16-3),select((ta_a16-1),(((ta_a2-1)+ta_a3)+(ta_a4-1)),(((-(ta_a2-1))+ta_a3)+(ta_a4-1)),(((ta_a2-1)-ta_a3)+(ta_a4-1))),(((-(ta_a2-1))-ta_a3)+(ta_a4-1)),select((ta_a16-5),(((ta_a2-1)+ta_a3)-(ta_a4-1)),(((-(ta_a2-1))+ta_a3)-(ta_a4-1)),(((ta_a2-1)-ta_a3)-(ta_a4-1)))),(((-(ta_a2-1))-ta_a3)-(ta_a4-1)),select((ta_a16-11),select((ta_a16-9),(((ta_a5-1)+ta_a3)+(ta_a4-1)),(((-(ta_a5-1))+ta_a3)+(ta_a4-1)),(((ta_a5-1)-ta_a3)+(ta_a4-1))),(((-(ta_a5-1))-ta_a3)+(ta_a4-1)),select((ta_a16-13),(((ta_a5-1)+ta_a3)-(ta_a4-1)),(((-(ta_a5-1))+ta_a3)-(ta_a4-1)),(((ta_a5-1)-ta_a3)-(ta_a4-1))))),(((-(ta_a5-1))-ta_a3)-(ta_a4-1)),select((ta_a16-23),select((ta_a16-19),select((ta_a16-17),(((ta_a5-1)+(ta_a2-1))+(ta_a4-1)),(((-(ta_a5-1))+(ta_a2-1))+(ta_a4-1)),(((ta_a5-1)-(ta_a2-1))+(ta_a4-1))),(((-(ta_a5-1))-(ta_a2-1))+(ta_a4-1)),select((ta_a16-21),(((ta_a5-1)+(ta_a2-1))-(ta_a4-1)),(((-(ta_a5-1))+(ta_a2-1))-(ta_a4-1)),(((ta_a5-1)-(ta_a2-1))-(ta_a4-1)))),(((-(ta_a5-1))-(ta_a2-1))-(ta_a4-1)),select((ta_a16-27),select((ta_a16-25),(((ta_a5-1)+(ta_a2-1))+ta_a3),(((-(ta_a5-1))+(ta_a2-1))+ta_a3),(((ta_a5-1)-(ta_a2-1))+ta_a3)),(((-(ta_a5-1))-(ta_a2-1))+ta_a3),select((ta_a16-29),(((ta_a5-1)+(ta_a2-1))-ta_a3),(((-(ta_a5-1))+(ta_a2-1))-ta_a3),select((ta_a16-31),(((ta_a5-1)-(ta_a2-1))-ta_a3),(((-(ta_a5-1))-(ta_a2-1))-ta_a3)))))),
  select((ta_a17-15),select((ta_a17-7),select((ta_a17-3),select((ta_a17-1),((ta_a2+(ta_a3-1))+(ta_a4-1)),(((-ta_a2)+(ta_a3-1))+(ta_a4-1)),((ta_a2-(ta_a3-1))+(ta_a4-1))),(((-ta_a2)-(ta_a3-1))+(ta_a4-1)),select((ta_a17-5),((ta_a2+(ta_a3-1))-(ta_a4-1)),(((-ta_a2)+(ta_a3-1))-(ta_a4-1)),((ta_a2-(ta_a3-1))-(ta_a4-1)))),(((-ta_a2)-(ta_a3-1))-(ta_a4-1)),select((ta_a17-11),select((ta_a17-9),((ta_a5+(ta_a3-1))+(ta_a4-1)),(((-ta_a5)+(ta_a3-1))+(ta_a4-1)),((ta_a5-(ta_a3-1))+(ta_a4-1))),(((-ta_a5)-(ta_a3-1))+(ta_a4-1)),select((ta_a17-13),((ta_a5+(ta_a3-1))-(ta_a4-1)),(((-ta_a5)+(ta_a3-1))-(ta_a4-1)),((ta_a5-(ta_a3-1))-(ta_a4-1))))),(((-ta_a5)-(ta_a3-1))-(ta_a4-1)),select((ta_a17-23),select((ta_a17-19),select((ta_a17-17),((ta_a5+ta_a2)+(ta_a4-1)),(((-ta_a5)+ta_a2)+(ta_a4-1)),((ta_a5-ta_a2)+(ta_a4-1))),(((-ta_a5)-ta_a2)+(ta_a4-1)),select((ta_a17-21),((ta_a5+ta_a2)-(ta_a4-1)),(((-ta_a5)+ta_a2)-(ta_a4-1)),((ta_a5-ta_a2)-(ta_a4-1)))),(((-ta_a5)-ta_a2)-(ta_a4-1)),select((ta_a17-27),select((ta_a17-25),((ta_a5+ta_a2)+(ta_a3-1)),(((-ta_a5)+ta_a2)+(ta_a3-1)),((ta_a5-ta_a2)+(ta_a3-1))),(((-ta_a5)-ta_a2)+(ta_a3-1)),select((ta_a17-29),((ta_a5+ta_a2)-(ta_a3-1)),(((-ta_a5)+ta_a2)-(ta_a3-1)),select((ta_a17-31),((ta_a5-ta_a2)-(ta_a3-1)),(((-ta_a5)-ta_a2)-(ta_a3-1))))))),
  select((ta_a18-15),select((ta_a18-7),select((ta_a18-3),select((ta_a18-1),((ta_a2+(ta_a3-1))+(ta_a4-1)),(((-ta_a2)+(ta_a3-1))+(ta_a4-1)),((ta_a2-(ta_a3-1))+(ta_a4-1))),(((-ta_a2)-(ta_a3-1))+(ta_a4-1)),select((ta_a18-5),((ta_a2+(ta_a3-1))-(ta_a4-1)),(((-ta_a2)+(ta_a3-1))-(ta_a4-1)),((ta_a2-(ta_a3-1))-(ta_a4-1)))),(((-ta_a2)-(ta_a3-1))-(ta_a4-1)),select((ta_a18-11),select((ta_a18-9),(((ta_a5-1)+(ta_a3-1))+(ta_a4-1)),(((-(ta_a5-1))+(ta_a3-1))+(ta_a4-1)),(((ta_a5-1)-(ta_a3-1))+(ta_a4-1))),(((-(ta_a5-1))-(ta_a3-1))+(ta_a4-1)),select((ta_a18-13),(((ta_a5-1)+(ta_a3-1))-(ta_a4-1)),(((-(ta_a5-1))+(ta_a3-1))-(ta_a4-1)),(((ta_a5-1)-(ta_a3-1))-(ta_a4-1))))),(((-(ta_a5-1))-(ta_a3-1))-(ta_a4-1)),select((ta_a18-23),select((ta_a18-19),select((ta_a18-17),(((ta_a5-1)+ta_a2)+(ta_a4-1)),(((-(ta_a5-1))+ta_a2)+(ta_a4-1)),(((ta_a5-1)-ta_a2)+(ta_a4-1))),(((-(ta_a5-1))-ta_a2)+(ta_a4-1)),select((ta_a18-21),(((ta_a5-1)+ta_a2)-(ta_a4-1)),(((-(ta_a5-1))+ta_a2)-(ta_a4-1)),(((ta_a5-1)-ta_a2)-(ta_a4-1)))),(((-(ta_a5-1))-ta_a2)-(ta_a4-1)),select((ta_a18-27),select((ta_a18-25),(((ta_a5-1)+ta_a2)+(ta_a3-1)),(((-(ta_a5-1))+ta_a2)+(ta_a3-1)),(((ta_a5-1)-ta_a2)+(ta_a3-1))),(((-(ta_a5-1))-ta_a2)+(ta_a3-1)),select((ta_a18-29),(((ta_a5-1)+ta_a2)-(ta_a3-1)),(((-(ta_a5-1))+ta_a2)-(ta_a3-1)),select((ta_a18-31),(((ta_a5-1)-ta_a2)-(ta_a3-1)),(((-(ta_a5-1))-ta_a2)-(ta_a3-1))))))),
  select((ta_a19-15),select((ta_a19-7),select((ta_a19-3),select((ta_a19-1),(((ta_a2-1)+(ta_a3-1))+(ta_a4-1)),(((-(ta_a2-1))+(ta_a3-1))+(ta_a4-1)),(((ta_a2-1)-(ta_a3-1))+(ta_a4-1))),(((-(ta_a2-1))-(ta_a3-1))+(ta_a4-1)),select((ta_a19-5),(((ta_a2-1)+(ta_a3-1))-(ta_a4-1)),(((-(ta_a2-1))+(ta_a3-1))-(ta_a4-1)),(((ta_a2-1)-(ta_a3-1))-(ta_a4-1)))),(((-(ta_a2-1))-(ta_a3-1))-(ta_a4-1)),select((ta_a19-11),select((ta_a19-9),((ta_a5+(ta_a3-1))+(ta_a4-1)),(((-ta_a5)+(ta_a3-1))+(ta_a4-1)),((ta_a5-(ta_a3-1))+(ta_a4-1))),(((-ta_a5)-(ta_a3-1))+(ta_a4-1)),select((ta_a19-13),((ta_a5+(ta_a3-1))-(ta_a4-1)),(((-ta_a5)+(ta_a3-1))-(ta_a4-1)),((ta_a5-(ta_a3-1))-(ta_a4-1))))),(((-ta_a5)-(ta_a3-1))-(ta_a4-1)),select((ta_a19-23),select((ta_a19-19),select((ta_a19-17),((ta_a5+(ta_a2-1))+(ta_a4-1)),(((-ta_a5)+(ta_a2-1))+(ta_a4-1)),((ta_a5-(ta_a2-1))+(ta_a4-1))),(((-ta_a5)-(ta_a2-1))+(ta_a4-1)),select((ta_a19-21),((ta_a5+(ta_a2-1))-(ta_a4-1)),(((-ta_a5)+(ta_a2-1))-(ta_a4-1)),((ta_a5-(ta_a2-1))-(ta_a4-1)))),(((-ta_a5)-(ta_a2-1))-(ta_a4-1)),select((ta_a19-27),select((ta_a19-25),((ta_a5+(ta_a2-1))+(ta_a3-1)),(((-ta_a5)+(ta_a2-1))+(ta_a3-1)),((ta_a5-(ta_a2-1))+(ta_a3-1))),(((-ta_a5)-(ta_a2-1))+(ta_a3-1)),select((ta_a19-29),((ta_a5+(ta_a2-1))-(ta_a3-1)),(((-ta_a5)+(ta_a2-1))-(ta_a3-1)),select((ta_a19-31),((ta_a5-(ta_a2-1))-(ta_a3-1)),(((-ta_a5)-(ta_a2-1))-(ta_a3-1))))))),
  select((ta_a20-15),select((ta_a20-7),select((ta_a20-3),select((ta_a20-1),(((ta_a2-1)+(ta_a3-1))+(ta_a4-1)),(((-(ta_a2-1))+(ta_a3-1))+(ta_a4-1)),(((ta_a2-1)-(ta_a3-1))+(ta_a4-1))),(((-(ta_a2-1))-(ta_a3-1))+(ta_a4-1)),select((ta_a20-5),(((ta_a2-1)+(ta_a3-1))-(ta_a4-1)),(((-(ta_a2-1))+(ta_a3-1))-(ta_a4-1)),(((ta_a2-1)-(ta_a3-1))-(ta_a4-1)))),(((-(ta_a2-1))-(ta_a3-1))-(ta_a4-1)),select((ta_a20-11),select((ta_a20-9),(((ta_a5-1)+(ta_a3-1))+(ta_a4-1)),(((-(ta_a5-1))+(ta_a3-1))+(ta_a4-1)),(((ta_a5-1)-(ta_a3-1))+(ta_a4-1))),(((-(ta_a5-1))-(ta_a3-1))+(ta_a4-1)),select((ta_a20-13),(((ta_a5-1)+(ta_a3-1))-(ta_a4-1)),(((-(ta_a5-1))+(ta_a3-1))-(ta_a4-1)),(((ta_a5-1)-(ta_a3-1))-(ta_a4-1))))),(((-(ta_a5-1))-(ta_a3-1))-(ta_a4-1)),select((ta_a20-23),select((ta_a20-19),select((ta_a20-17),(((ta_a5-1)+(ta_a2-1))+(ta_a4-1)),(((-(ta_a5-1))+(ta_a2-1))+(ta_a4-1)),(((ta_a5-1)-(ta_a2-1))+(ta_a4-1))),(((-(ta_a5-1))-(ta_a2-1))+(ta_a4-1)),select((ta_a20-21),(((ta_a5-1)+(ta_a2-1))-(ta_a4-1)),(((-(ta_a5-1))+(ta_a2-1))-(ta_a4-1)),(((ta_a5-1)-(ta_a2-1))-(ta_a4-1)))),(((-(ta_a5-1))-(ta_a2-1))-(ta_a4-1)),select((ta_a20-27),select((ta_a20-25),(((ta_a5-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a5-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a5-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a5-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a20-29),(((ta_a5-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a5-1))+(ta_a2-1))-(ta_a3-1)),select((ta_a20-31),(((ta_a5-1)-(ta_a2-1))-(ta_a3-1)),(((-(ta_a5-1))-(ta_a2-1))-(ta_a3-1))))))))
}
#declare ta_c68 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13, ta_a14) {
  ta_c69(mod(mod((((34*(ta_a1+ta_a2))+10)*(ta_a1+ta_a2)),289),32),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  mod(mod((((34*(ta_a7+ta_a2))+10)*(ta_a7+ta_a2)),289),32),
  mod(mod((((34*(ta_a8+ta_a2))+10)*(ta_a8+ta_a2)),289),32),
  mod(mod((((34*(ta_a9+ta_a2))+10)*(ta_a9+ta_a2)),289),32),
  mod(mod((((34*(ta_a10+ta_a2))+10)*(ta_a10+ta_a2)),289),32),
  mod(mod((((34*(ta_a11+ta_a2))+10)*(ta_a11+ta_a2)),289),32),
  mod(mod((((34*(ta_a12+ta_a2))+10)*(ta_a12+ta_a2)),289),32),
  mod(mod((((34*(ta_a13+ta_a2))+10)*(ta_a13+ta_a2)),289),32),
  mod(mod((((34*(ta_a1+ta_a14))+10)*(ta_a1+ta_a14)),289),32),
  mod(mod((((34*(ta_a7+ta_a14))+10)*(ta_a7+ta_a14)),289),32),
  mod(mod((((34*(ta_a8+ta_a14))+10)*(ta_a8+ta_a14)),289),32),
  mod(mod((((34*(ta_a9+ta_a14))+10)*(ta_a9+ta_a14)),289),32),
  mod(mod((((34*(ta_a10+ta_a14))+10)*(ta_a10+ta_a14)),289),32),
  mod(mod((((34*(ta_a11+ta_a14))+10)*(ta_a11+ta_a14)),289),32),
  mod(mod((((34*(ta_a12+ta_a14))+10)*(ta_a12+ta_a14)),289),32),
  mod(mod((((34*(ta_a13+ta_a14))+10)*(ta_a13+ta_a14)),289),32))
}
#declare ta_c67 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_c68(mod((((34*ta_a1)+10)*ta_a1),289),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  ta_a7,
  mod((((34*ta_a8)+10)*ta_a8),289),
  mod((((34*ta_a9)+10)*ta_a9),289),
  mod((((34*ta_a10)+10)*ta_a10),289),
  mod((((34*ta_a1)+44)*(ta_a1+1)),289),
  mod((((34*ta_a8)+44)*(ta_a8+1)),289),
  mod((((34*ta_a9)+44)*(ta_a9+1)),289),
  mod((((34*ta_a10)+44)*(ta_a10+1)),289),
  select(((ta_a3+1)-(ta_a2-0.5)),(ta_a3+1),0))
}
#declare ta_c66 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9) {
  ta_c67((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  ta_a7,
  ta_a8,
  (mod((((34*ta_a9)+10)*ta_a9),289)+ta_a2),
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2),
  (mod((((34*ta_a9)+44)*(ta_a9+1)),289)+ta_a2))
}
#declare ta_c65 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9) {
  ta_c66((mod((((34*ta_a1)+10)*ta_a1),289)+ta_a2),
  ta_a3,
  ta_a4,
  ta_a5,
  ta_a6,
  ta_a7,
  ta_a8,
  ta_a9,
  (mod((((34*ta_a1)+44)*(ta_a1+1)),289)+ta_a2))
}
#declare ta_sn0 = function(ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7) {
  ta_c65(mod((floor(ta_a1)+ta_a5),289),
  mod((floor(ta_a2)+ta_a5),289),
  mod((floor(ta_a3)+ta_a5),289),
  ta_a6,
  mod((mod((floor(ta_a4)+ta_a7),ta_a6)+ta_a6),ta_a6),
  (ta_a2-floor(ta_a2)),
  (ta_a3-floor(ta_a3)),
  (ta_a4-floor(ta_a4)),
  (ta_a1-floor(ta_a1)))
}
// texture value
#declare ta_c74 = function(ta_a1, ta_a2, ta_a3) {
  pow(min(max(min(max(((1.3*(abs(ta_sn0(ta_a1,ta_a2,ta_a3,0,0,3,0))+(0.5*abs(ta_sn0((ta_a1*2),(ta_a2*2),(ta_a3*2),0,1,3,1)))))/max(0.6,0.6)),0),1),0),1),max(0.35,0.35))
}
#declare ta_value = function(x, y, z) {
  ta_c74(((x+(((2*(0.5+(0.5*ta_sn0((x*1.5),(y*1.5),(z*1.5),0,0,2,0))))-1)*0.08))*3),
  ((y+(((2*(0.5+(0.5*ta_sn0((x*1.5),(y*1.5),(z*1.5),0,101,2,1))))-1)*0.08))*3),
  (((z+(((2*(0.5+(0.5*ta_sn0((x*1.5),(y*1.5),(z*1.5),0,203,2,1))))-1)*0.08))*3)+0.37))
}
// colour channel
#declare ta_c77 = function(ta_a1, ta_a2) {
  select((ta_a2-1),((((((0.4600000000000002*(ta_a1-ta_a2))+(-0.7600000000000001))*(ta_a1-ta_a2))+(-0.30000000000000004))*(ta_a1-ta_a2))+0.9),(((((((-0.020000000000000052)*(ta_a1-ta_a2))+0.18000000000000002)*(ta_a1-ta_a2))+(-0.44))*(ta_a1-ta_a2))+0.3))
}
#declare ta_c76 = function(ta_a1) {
  ta_c77(ta_a1,
  min(floor(ta_a1),1))
}
#declare ta_c75 = function(ta_a1) {
  ta_c76((2*min(max(ta_a1,0),1)))
}
#declare ta_r = function(x, y, z) {
  ta_c75(ta_value(x,y,z))
}
// colour channel
#declare ta_c80 = function(ta_a1, ta_a2) {
  select((ta_a2-1),((((((0.07500000000000018*(ta_a1-ta_a2))+(-0.2250000000000001))*(ta_a1-ta_a2))+(-0.15000000000000002))*(ta_a1-ta_a2))+1),((((((0.2999999999999998*(ta_a1-ta_a2))+(-0.375))*(ta_a1-ta_a2))+(-0.375))*(ta_a1-ta_a2))+0.7))
}
#declare ta_c79 = function(ta_a1) {
  ta_c80(ta_a1,
  min(floor(ta_a1),1))
}
#declare ta_c78 = function(ta_a1) {
  ta_c79((2*min(max(ta_a1,0),1)))
}
#declare ta_g = function(x, y, z) {
  ta_c78(ta_value(x,y,z))
}
// colour channel
#declare ta_c83 = function(ta_a1, ta_a2) {
  select((ta_a2-1),(((((((-0.049999999999999906)*(ta_a1-ta_a2))+(-0.02500000000000005))*(ta_a1-ta_a2))+(-0.07500000000000001))*(ta_a1-ta_a2))+1),((((((0.32499999999999984*(ta_a1-ta_a2))+(-0.44999999999999996))*(ta_a1-ta_a2))+(-0.275))*(ta_a1-ta_a2))+0.85))
}
#declare ta_c82 = function(ta_a1) {
  ta_c83(ta_a1,
  min(floor(ta_a1),1))
}
#declare ta_c81 = function(ta_a1) {
  ta_c82((2*min(max(ta_a1,0),1)))
}
#declare ta_b = function(x, y, z) {
  ta_c81(ta_value(x,y,z))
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
