// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: texture functions for POV-Ray 3.7 (exact noise)
//   ta_value(x,y,z): the texture value; ta_r/_g/_b(x,y,z): its colour
//   ta_pigment: that colour as a pigment; ta_normal: the value as bumps
// time folded: the frame at t = 0.25
// smoothstep(lo, hi, x)
#declare ta_ssp64 = function(ta_a0) {
  ((ta_a0*ta_a0)*(3-(2*ta_a0)))
}
#declare ta_ss65 = function(ta_a0, ta_a1, ta_a2) {
  select((ta_a2-ta_a0),0,select((ta_a2-ta_a1),ta_ssp64(((ta_a2-ta_a0)/(ta_a1-ta_a0))),1))
}
// exact signed 4-D noise (lib/noise_tmpl.h): function(x, y, z, w, 289 + seed, wperiod, wperiod + seed % wperiod)
#declare ta_n75 = function(ta_a0, ta_a1, ta_a2) {
  (0.64*(ta_a1+(ta_a0*(ta_a2-ta_a1))))
}
#declare ta_n74 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5) {
  ta_n75(ta_a1,(ta_a2+(ta_a0*(ta_a3-ta_a2))),(ta_a4+(ta_a0*(ta_a5-ta_a4))))
}
#declare ta_n73 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10) {
  ta_n74(ta_a1,ta_a2,(ta_a3+(ta_a0*(ta_a4-ta_a3))),(ta_a5+(ta_a0*(ta_a6-ta_a5))),(ta_a7+(ta_a0*(ta_a8-ta_a7))),(ta_a9+(ta_a0*(ta_a10-ta_a9))))
}
#declare ta_n72 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13, ta_a14, ta_a15, ta_a16, ta_a17, ta_a18, ta_a19) {
  ta_n73(ta_a1,ta_a2,ta_a3,(ta_a4+(ta_a0*(ta_a5-ta_a4))),(ta_a6+(ta_a0*(ta_a7-ta_a6))),(ta_a8+(ta_a0*(ta_a9-ta_a8))),(ta_a10+(ta_a0*(ta_a11-ta_a10))),(ta_a12+(ta_a0*(ta_a13-ta_a12))),(ta_a14+(ta_a0*(ta_a15-ta_a14))),(ta_a16+(ta_a0*(ta_a17-ta_a16))),(ta_a18+(ta_a0*(ta_a19-ta_a18))))
}
#declare ta_n71 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13, ta_a14, ta_a15, ta_a16, ta_a17, ta_a18, ta_a19) {
  ta_n72((((ta_a0*ta_a0)*ta_a0)*((ta_a0*((ta_a0*6)-15))+10)),(((ta_a1*ta_a1)*ta_a1)*((ta_a1*((ta_a1*6)-15))+10)),(((ta_a2*ta_a2)*ta_a2)*((ta_a2*((ta_a2*6)-15))+10)),(((ta_a3*ta_a3)*ta_a3)*((ta_a3*((ta_a3*6)-15))+10)),
  select((ta_a4-15),select((ta_a4-7),select((ta_a4-3),select((ta_a4-1),((ta_a1+ta_a2)+ta_a3),(((-ta_a1)+ta_a2)+ta_a3),((ta_a1-ta_a2)+ta_a3)),(((-ta_a1)-ta_a2)+ta_a3),select((ta_a4-5),((ta_a1+ta_a2)-ta_a3),(((-ta_a1)+ta_a2)-ta_a3),((ta_a1-ta_a2)-ta_a3))),(((-ta_a1)-ta_a2)-ta_a3),select((ta_a4-11),select((ta_a4-9),((ta_a0+ta_a2)+ta_a3),(((-ta_a0)+ta_a2)+ta_a3),((ta_a0-ta_a2)+ta_a3)),(((-ta_a0)-ta_a2)+ta_a3),select((ta_a4-13),((ta_a0+ta_a2)-ta_a3),(((-ta_a0)+ta_a2)-ta_a3),((ta_a0-ta_a2)-ta_a3)))),(((-ta_a0)-ta_a2)-ta_a3),select((ta_a4-23),select((ta_a4-19),select((ta_a4-17),((ta_a0+ta_a1)+ta_a3),(((-ta_a0)+ta_a1)+ta_a3),((ta_a0-ta_a1)+ta_a3)),(((-ta_a0)-ta_a1)+ta_a3),select((ta_a4-21),((ta_a0+ta_a1)-ta_a3),(((-ta_a0)+ta_a1)-ta_a3),((ta_a0-ta_a1)-ta_a3))),(((-ta_a0)-ta_a1)-ta_a3),select((ta_a4-27),select((ta_a4-25),((ta_a0+ta_a1)+ta_a2),(((-ta_a0)+ta_a1)+ta_a2),((ta_a0-ta_a1)+ta_a2)),(((-ta_a0)-ta_a1)+ta_a2),select((ta_a4-29),((ta_a0+ta_a1)-ta_a2),(((-ta_a0)+ta_a1)-ta_a2),select((ta_a4-31),((ta_a0-ta_a1)-ta_a2),(((-ta_a0)-ta_a1)-ta_a2)))))),
  select((ta_a5-15),select((ta_a5-7),select((ta_a5-3),select((ta_a5-1),((ta_a1+ta_a2)+ta_a3),(((-ta_a1)+ta_a2)+ta_a3),((ta_a1-ta_a2)+ta_a3)),(((-ta_a1)-ta_a2)+ta_a3),select((ta_a5-5),((ta_a1+ta_a2)-ta_a3),(((-ta_a1)+ta_a2)-ta_a3),((ta_a1-ta_a2)-ta_a3))),(((-ta_a1)-ta_a2)-ta_a3),select((ta_a5-11),select((ta_a5-9),(((ta_a0-1)+ta_a2)+ta_a3),(((-(ta_a0-1))+ta_a2)+ta_a3),(((ta_a0-1)-ta_a2)+ta_a3)),(((-(ta_a0-1))-ta_a2)+ta_a3),select((ta_a5-13),(((ta_a0-1)+ta_a2)-ta_a3),(((-(ta_a0-1))+ta_a2)-ta_a3),(((ta_a0-1)-ta_a2)-ta_a3)))),(((-(ta_a0-1))-ta_a2)-ta_a3),select((ta_a5-23),select((ta_a5-19),select((ta_a5-17),(((ta_a0-1)+ta_a1)+ta_a3),(((-(ta_a0-1))+ta_a1)+ta_a3),(((ta_a0-1)-ta_a1)+ta_a3)),(((-(ta_a0-1))-ta_a1)+ta_a3),select((ta_a5-21),(((ta_a0-1)+ta_a1)-ta_a3),(((-(ta_a0-1))+ta_a1)-ta_a3),(((ta_a0-1)-ta_a1)-ta_a3))),(((-(ta_a0-1))-ta_a1)-ta_a3),select((ta_a5-27),select((ta_a5-25),(((ta_a0-1)+ta_a1)+ta_a2),(((-(ta_a0-1))+ta_a1)+ta_a2),(((ta_a0-1)-ta_a1)+ta_a2)),(((-(ta_a0-1))-ta_a1)+ta_a2),select((ta_a5-29),(((ta_a0-1)+ta_a1)-ta_a2),(((-(ta_a0-1))+ta_a1)-ta_a2),select((ta_a5-31),(((ta_a0-1)-ta_a1)-ta_a2),(((-(ta_a0-1))-ta_a1)-ta_a2)))))),
  select((ta_a6-15),select((ta_a6-7),select((ta_a6-3),select((ta_a6-1),(((ta_a1-1)+ta_a2)+ta_a3),(((-(ta_a1-1))+ta_a2)+ta_a3),(((ta_a1-1)-ta_a2)+ta_a3)),(((-(ta_a1-1))-ta_a2)+ta_a3),select((ta_a6-5),(((ta_a1-1)+ta_a2)-ta_a3),(((-(ta_a1-1))+ta_a2)-ta_a3),(((ta_a1-1)-ta_a2)-ta_a3))),(((-(ta_a1-1))-ta_a2)-ta_a3),select((ta_a6-11),select((ta_a6-9),((ta_a0+ta_a2)+ta_a3),(((-ta_a0)+ta_a2)+ta_a3),((ta_a0-ta_a2)+ta_a3)),(((-ta_a0)-ta_a2)+ta_a3),select((ta_a6-13),((ta_a0+ta_a2)-ta_a3),(((-ta_a0)+ta_a2)-ta_a3),((ta_a0-ta_a2)-ta_a3)))),(((-ta_a0)-ta_a2)-ta_a3),select((ta_a6-23),select((ta_a6-19),select((ta_a6-17),((ta_a0+(ta_a1-1))+ta_a3),(((-ta_a0)+(ta_a1-1))+ta_a3),((ta_a0-(ta_a1-1))+ta_a3)),(((-ta_a0)-(ta_a1-1))+ta_a3),select((ta_a6-21),((ta_a0+(ta_a1-1))-ta_a3),(((-ta_a0)+(ta_a1-1))-ta_a3),((ta_a0-(ta_a1-1))-ta_a3))),(((-ta_a0)-(ta_a1-1))-ta_a3),select((ta_a6-27),select((ta_a6-25),((ta_a0+(ta_a1-1))+ta_a2),(((-ta_a0)+(ta_a1-1))+ta_a2),((ta_a0-(ta_a1-1))+ta_a2)),(((-ta_a0)-(ta_a1-1))+ta_a2),select((ta_a6-29),((ta_a0+(ta_a1-1))-ta_a2),(((-ta_a0)+(ta_a1-1))-ta_a2),select((ta_a6-31),((ta_a0-(ta_a1-1))-ta_a2),(((-ta_a0)-(ta_a1-1))-ta_a2)))))),
  select((ta_a7-15),select((ta_a7-7),select((ta_a7-3),select((ta_a7-1),(((ta_a1-1)+ta_a2)+ta_a3),(((-(ta_a1-1))+ta_a2)+ta_a3),(((ta_a1-1)-ta_a2)+ta_a3)),(((-(ta_a1-1))-ta_a2)+ta_a3),select((ta_a7-5),(((ta_a1-1)+ta_a2)-ta_a3),(((-(ta_a1-1))+ta_a2)-ta_a3),(((ta_a1-1)-ta_a2)-ta_a3))),(((-(ta_a1-1))-ta_a2)-ta_a3),select((ta_a7-11),select((ta_a7-9),(((ta_a0-1)+ta_a2)+ta_a3),(((-(ta_a0-1))+ta_a2)+ta_a3),(((ta_a0-1)-ta_a2)+ta_a3)),(((-(ta_a0-1))-ta_a2)+ta_a3),select((ta_a7-13),(((ta_a0-1)+ta_a2)-ta_a3),(((-(ta_a0-1))+ta_a2)-ta_a3),(((ta_a0-1)-ta_a2)-ta_a3)))),(((-(ta_a0-1))-ta_a2)-ta_a3),select((ta_a7-23),select((ta_a7-19),select((ta_a7-17),(((ta_a0-1)+(ta_a1-1))+ta_a3),(((-(ta_a0-1))+(ta_a1-1))+ta_a3),(((ta_a0-1)-(ta_a1-1))+ta_a3)),(((-(ta_a0-1))-(ta_a1-1))+ta_a3),select((ta_a7-21),(((ta_a0-1)+(ta_a1-1))-ta_a3),(((-(ta_a0-1))+(ta_a1-1))-ta_a3),(((ta_a0-1)-(ta_a1-1))-ta_a3))),(((-(ta_a0-1))-(ta_a1-1))-ta_a3),select((ta_a7-27),select((ta_a7-25),(((ta_a0-1)+(ta_a1-1))+ta_a2),(((-(ta_a0-1))+(ta_a1-1))+ta_a2),(((ta_a0-1)-(ta_a1-1))+ta_a2)),(((-(ta_a0-1))-(ta_a1-1))+ta_a2),select((ta_a7-29),(((ta_a0-1)+(ta_a1-1))-ta_a2),(((-(ta_a0-1))+(ta_a1-1))-ta_a2),select((ta_a7-31),(((ta_a0-1)-(ta_a1-1))-ta_a2),(((-(ta_a0-1))-(ta_a1-1))-ta_a2)))))),
  select((ta_a8-15),select((ta_a8-7),select((ta_a8-3),select((ta_a8-1),((ta_a1+(ta_a2-1))+ta_a3),(((-ta_a1)+(ta_a2-1))+ta_a3),((ta_a1-(ta_a2-1))+ta_a3)),(((-ta_a1)-(ta_a2-1))+ta_a3),select((ta_a8-5),((ta_a1+(ta_a2-1))-ta_a3),(((-ta_a1)+(ta_a2-1))-ta_a3),((ta_a1-(ta_a2-1))-ta_a3))),(((-ta_a1)-(ta_a2-1))-ta_a3),select((ta_a8-11),select((ta_a8-9),((ta_a0+(ta_a2-1))+ta_a3),(((-ta_a0)+(ta_a2-1))+ta_a3),((ta_a0-(ta_a2-1))+ta_a3)),(((-ta_a0)-(ta_a2-1))+ta_a3),select((ta_a8-13),((ta_a0+(ta_a2-1))-ta_a3),(((-ta_a0)+(ta_a2-1))-ta_a3),((ta_a0-(ta_a2-1))-ta_a3)))),(((-ta_a0)-(ta_a2-1))-ta_a3),select((ta_a8-23),select((ta_a8-19),select((ta_a8-17),((ta_a0+ta_a1)+ta_a3),(((-ta_a0)+ta_a1)+ta_a3),((ta_a0-ta_a1)+ta_a3)),(((-ta_a0)-ta_a1)+ta_a3),select((ta_a8-21),((ta_a0+ta_a1)-ta_a3),(((-ta_a0)+ta_a1)-ta_a3),((ta_a0-ta_a1)-ta_a3))),(((-ta_a0)-ta_a1)-ta_a3),select((ta_a8-27),select((ta_a8-25),((ta_a0+ta_a1)+(ta_a2-1)),(((-ta_a0)+ta_a1)+(ta_a2-1)),((ta_a0-ta_a1)+(ta_a2-1))),(((-ta_a0)-ta_a1)+(ta_a2-1)),select((ta_a8-29),((ta_a0+ta_a1)-(ta_a2-1)),(((-ta_a0)+ta_a1)-(ta_a2-1)),select((ta_a8-31),((ta_a0-ta_a1)-(ta_a2-1)),(((-ta_a0)-ta_a1)-(ta_a2-1))))))),
  select((ta_a9-15),select((ta_a9-7),select((ta_a9-3),select((ta_a9-1),((ta_a1+(ta_a2-1))+ta_a3),(((-ta_a1)+(ta_a2-1))+ta_a3),((ta_a1-(ta_a2-1))+ta_a3)),(((-ta_a1)-(ta_a2-1))+ta_a3),select((ta_a9-5),((ta_a1+(ta_a2-1))-ta_a3),(((-ta_a1)+(ta_a2-1))-ta_a3),((ta_a1-(ta_a2-1))-ta_a3))),(((-ta_a1)-(ta_a2-1))-ta_a3),select((ta_a9-11),select((ta_a9-9),(((ta_a0-1)+(ta_a2-1))+ta_a3),(((-(ta_a0-1))+(ta_a2-1))+ta_a3),(((ta_a0-1)-(ta_a2-1))+ta_a3)),(((-(ta_a0-1))-(ta_a2-1))+ta_a3),select((ta_a9-13),(((ta_a0-1)+(ta_a2-1))-ta_a3),(((-(ta_a0-1))+(ta_a2-1))-ta_a3),(((ta_a0-1)-(ta_a2-1))-ta_a3)))),(((-(ta_a0-1))-(ta_a2-1))-ta_a3),select((ta_a9-23),select((ta_a9-19),select((ta_a9-17),(((ta_a0-1)+ta_a1)+ta_a3),(((-(ta_a0-1))+ta_a1)+ta_a3),(((ta_a0-1)-ta_a1)+ta_a3)),(((-(ta_a0-1))-ta_a1)+ta_a3),select((ta_a9-21),(((ta_a0-1)+ta_a1)-ta_a3),(((-(ta_a0-1))+ta_a1)-ta_a3),(((ta_a0-1)-ta_a1)-ta_a3))),(((-(ta_a0-1))-ta_a1)-ta_a3),select((ta_a9-27),select((ta_a9-25),(((ta_a0-1)+ta_a1)+(ta_a2-1)),(((-(ta_a0-1))+ta_a1)+(ta_a2-1)),(((ta_a0-1)-ta_a1)+(ta_a2-1))),(((-(ta_a0-1))-ta_a1)+(ta_a2-1)),select((ta_a9-29),(((ta_a0-1)+ta_a1)-(ta_a2-1)),(((-(ta_a0-1))+ta_a1)-(ta_a2-1)),select((ta_a9-31),(((ta_a0-1)-ta_a1)-(ta_a2-1)),(((-(ta_a0-1))-ta_a1)-(ta_a2-1))))))),
  select((ta_a10-15),select((ta_a10-7),select((ta_a10-3),select((ta_a10-1),(((ta_a1-1)+(ta_a2-1))+ta_a3),(((-(ta_a1-1))+(ta_a2-1))+ta_a3),(((ta_a1-1)-(ta_a2-1))+ta_a3)),(((-(ta_a1-1))-(ta_a2-1))+ta_a3),select((ta_a10-5),(((ta_a1-1)+(ta_a2-1))-ta_a3),(((-(ta_a1-1))+(ta_a2-1))-ta_a3),(((ta_a1-1)-(ta_a2-1))-ta_a3))),(((-(ta_a1-1))-(ta_a2-1))-ta_a3),select((ta_a10-11),select((ta_a10-9),((ta_a0+(ta_a2-1))+ta_a3),(((-ta_a0)+(ta_a2-1))+ta_a3),((ta_a0-(ta_a2-1))+ta_a3)),(((-ta_a0)-(ta_a2-1))+ta_a3),select((ta_a10-13),((ta_a0+(ta_a2-1))-ta_a3),(((-ta_a0)+(ta_a2-1))-ta_a3),((ta_a0-(ta_a2-1))-ta_a3)))),(((-ta_a0)-(ta_a2-1))-ta_a3),select((ta_a10-23),select((ta_a10-19),select((ta_a10-17),((ta_a0+(ta_a1-1))+ta_a3),(((-ta_a0)+(ta_a1-1))+ta_a3),((ta_a0-(ta_a1-1))+ta_a3)),(((-ta_a0)-(ta_a1-1))+ta_a3),select((ta_a10-21),((ta_a0+(ta_a1-1))-ta_a3),(((-ta_a0)+(ta_a1-1))-ta_a3),((ta_a0-(ta_a1-1))-ta_a3))),(((-ta_a0)-(ta_a1-1))-ta_a3),select((ta_a10-27),select((ta_a10-25),((ta_a0+(ta_a1-1))+(ta_a2-1)),(((-ta_a0)+(ta_a1-1))+(ta_a2-1)),((ta_a0-(ta_a1-1))+(ta_a2-1))),(((-ta_a0)-(ta_a1-1))+(ta_a2-1)),select((ta_a10-29),((ta_a0+(ta_a1-1))-(ta_a2-1)),(((-ta_a0)+(ta_a1-1))-(ta_a2-1)),select((ta_a10-31),((ta_a0-(ta_a1-1))-(ta_a2-1)),(((-ta_a0)-(ta_a1-1))-(ta_a2-1))))))),
  select((ta_a11-15),select((ta_a11-7),select((ta_a11-3),select((ta_a11-1),(((ta_a1-1)+(ta_a2-1))+ta_a3),(((-(ta_a1-1))+(ta_a2-1))+ta_a3),(((ta_a1-1)-(ta_a2-1))+ta_a3)),(((-(ta_a1-1))-(ta_a2-1))+ta_a3),select((ta_a11-5),(((ta_a1-1)+(ta_a2-1))-ta_a3),(((-(ta_a1-1))+(ta_a2-1))-ta_a3),(((ta_a1-1)-(ta_a2-1))-ta_a3))),(((-(ta_a1-1))-(ta_a2-1))-ta_a3),select((ta_a11-11),select((ta_a11-9),(((ta_a0-1)+(ta_a2-1))+ta_a3),(((-(ta_a0-1))+(ta_a2-1))+ta_a3),(((ta_a0-1)-(ta_a2-1))+ta_a3)),(((-(ta_a0-1))-(ta_a2-1))+ta_a3),select((ta_a11-13),(((ta_a0-1)+(ta_a2-1))-ta_a3),(((-(ta_a0-1))+(ta_a2-1))-ta_a3),(((ta_a0-1)-(ta_a2-1))-ta_a3)))),(((-(ta_a0-1))-(ta_a2-1))-ta_a3),select((ta_a11-23),select((ta_a11-19),select((ta_a11-17),(((ta_a0-1)+(ta_a1-1))+ta_a3),(((-(ta_a0-1))+(ta_a1-1))+ta_a3),(((ta_a0-1)-(ta_a1-1))+ta_a3)),(((-(ta_a0-1))-(ta_a1-1))+ta_a3),select((ta_a11-21),(((ta_a0-1)+(ta_a1-1))-ta_a3),(((-(ta_a0-1))+(ta_a1-1))-ta_a3),(((ta_a0-1)-(ta_a1-1))-ta_a3))),(((-(ta_a0-1))-(ta_a1-1))-ta_a3),select((ta_a11-27),select((ta_a11-25),(((ta_a0-1)+(ta_a1-1))+(ta_a2-1)),(((-(ta_a0-1))+(ta_a1-1))+(ta_a2-1)),(((ta_a0-1)-(ta_a1-1))+(ta_a2-1))),(((-(ta_a0-1))-(ta_a1-1))+(ta_a2-1)),select((ta_a11-29),(((ta_a0-1)+(ta_a1-1))-(ta_a2-1)),(((-(ta_a0-1))+(ta_a1-1))-(ta_a2-1)),select((ta_a11-31),(((ta_a0-1)-(ta_a1-1))-(ta_a2-1)),(((-(ta_a0-1))-(ta_a1-1))-(ta_a2-1))))))),
  select((ta_a12-15),select((ta_a12-7),select((ta_a12-3),select((ta_a12-1),((ta_a1+ta_a2)+(ta_a3-1)),(((-ta_a1)+ta_a2)+(ta_a3-1)),((ta_a1-ta_a2)+(ta_a3-1))),(((-ta_a1)-ta_a2)+(ta_a3-1)),select((ta_a12-5),((ta_a1+ta_a2)-(ta_a3-1)),(((-ta_a1)+ta_a2)-(ta_a3-1)),((ta_a1-ta_a2)-(ta_a3-1)))),(((-ta_a1)-ta_a2)-(ta_a3-1)),select((ta_a12-11),select((ta_a12-9),((ta_a0+ta_a2)+(ta_a3-1)),(((-ta_a0)+ta_a2)+(ta_a3-1)),((ta_a0-ta_a2)+(ta_a3-1))),(((-ta_a0)-ta_a2)+(ta_a3-1)),select((ta_a12-13),((ta_a0+ta_a2)-(ta_a3-1)),(((-ta_a0)+ta_a2)-(ta_a3-1)),((ta_a0-ta_a2)-(ta_a3-1))))),(((-ta_a0)-ta_a2)-(ta_a3-1)),select((ta_a12-23),select((ta_a12-19),select((ta_a12-17),((ta_a0+ta_a1)+(ta_a3-1)),(((-ta_a0)+ta_a1)+(ta_a3-1)),((ta_a0-ta_a1)+(ta_a3-1))),(((-ta_a0)-ta_a1)+(ta_a3-1)),select((ta_a12-21),((ta_a0+ta_a1)-(ta_a3-1)),(((-ta_a0)+ta_a1)-(ta_a3-1)),((ta_a0-ta_a1)-(ta_a3-1)))),(((-ta_a0)-ta_a1)-(ta_a3-1)),select((ta_a12-27),select((ta_a12-25),((ta_a0+ta_a1)+ta_a2),(((-ta_a0)+ta_a1)+ta_a2),((ta_a0-ta_a1)+ta_a2)),(((-ta_a0)-ta_a1)+ta_a2),select((ta_a12-29),((ta_a0+ta_a1)-ta_a2),(((-ta_a0)+ta_a1)-ta_a2),select((ta_a12-31),((ta_a0-ta_a1)-ta_a2),(((-ta_a0)-ta_a1)-ta_a2)))))),
  select((ta_a13-15),select((ta_a13-7),select((ta_a13-3),select((ta_a13-1),((ta_a1+ta_a2)+(ta_a3-1)),(((-ta_a1)+ta_a2)+(ta_a3-1)),((ta_a1-ta_a2)+(ta_a3-1))),(((-ta_a1)-ta_a2)+(ta_a3-1)),select((ta_a13-5),((ta_a1+ta_a2)-(ta_a3-1)),(((-ta_a1)+ta_a2)-(ta_a3-1)),((ta_a1-ta_a2)-(ta_a3-1)))),(((-ta_a1)-ta_a2)-(ta_a3-1)),select((ta_a13-11),select((ta_a13-9),(((ta_a0-1)+ta_a2)+(ta_a3-1)),(((-(ta_a0-1))+ta_a2)+(ta_a3-1)),(((ta_a0-1)-ta_a2)+(ta_a3-1))),(((-(ta_a0-1))-ta_a2)+(ta_a3-1)),select((ta_a13-13),(((ta_a0-1)+ta_a2)-(ta_a3-1)),(((-(ta_a0-1))+ta_a2)-(ta_a3-1)),(((ta_a0-1)-ta_a2)-(ta_a3-1))))),(((-(ta_a0-1))-ta_a2)-(ta_a3-1)),select((ta_a13-23),select((ta_a13-19),select((ta_a13-17),(((ta_a0-1)+ta_a1)+(ta_a3-1)),(((-(ta_a0-1))+ta_a1)+(ta_a3-1)),(((ta_a0-1)-ta_a1)+(ta_a3-1))),(((-(ta_a0-1))-ta_a1)+(ta_a3-1)),select((ta_a13-21),(((ta_a0-1)+ta_a1)-(ta_a3-1)),(((-(ta_a0-1))+ta_a1)-(ta_a3-1)),(((ta_a0-1)-ta_a1)-(ta_a3-1)))),(((-(ta_a0-1))-ta_a1)-(ta_a3-1)),select((ta_a13-27),select((ta_a13-25),(((ta_a0-1)+ta_a1)+ta_a2),(((-(ta_a0-1))+ta_a1)+ta_a2),(((ta_a0-1)-ta_a1)+ta_a2)),(((-(ta_a0-1))-ta_a1)+ta_a2),select((ta_a13-29),(((ta_a0-1)+ta_a1)-ta_a2),(((-(ta_a0-1))+ta_a1)-ta_a2),select((ta_a13-31),(((ta_a0-1)-ta_a1)-ta_a2),(((-(ta_a0-1))-ta_a1)-ta_a2)))))),
  select((ta_a14-15),select((ta_a14-7),select((ta_a14-3),select((ta_a14-1),(((ta_a1-1)+ta_a2)+(ta_a3-1)),(((-(ta_a1-1))+ta_a2)+(ta_a3-1)),(((ta_a1-1)-ta_a2)+(ta_a3-1))),(((-(ta_a1-1))-ta_a2)+(ta_a3-1)),select((ta_a14-5),(((ta_a1-1)+ta_a2)-(ta_a3-1)),(((-(ta_a1-1))+ta_a2)-(ta_a3-1)),(((ta_a1-1)-ta_a2)-(ta_a3-1)))),(((-(ta_a1-1))-ta_a2)-(ta_a3-1)),select((ta_a14-11),select((ta_a14-9),((ta_a0+ta_a2)+(ta_a3-1)),(((-ta_a0)+ta_a2)+(ta_a3-1)),((ta_a0-ta_a2)+(ta_a3-1))),(((-ta_a0)-ta_a2)+(ta_a3-1)),select((ta_a14-13),((ta_a0+ta_a2)-(ta_a3-1)),(((-ta_a0)+ta_a2)-(ta_a3-1)),((ta_a0-ta_a2)-(ta_a3-1))))),(((-ta_a0)-ta_a2)-(ta_a3-1)),select((ta_a14-23),select((ta_a14-19),select((ta_a14-17),((ta_a0+(ta_a1-1))+(ta_a3-1)),(((-ta_a0)+(ta_a1-1))+(ta_a3-1)),((ta_a0-(ta_a1-1))+(ta_a3-1))),(((-ta_a0)-(ta_a1-1))+(ta_a3-1)),select((ta_a14-21),((ta_a0+(ta_a1-1))-(ta_a3-1)),(((-ta_a0)+(ta_a1-1))-(ta_a3-1)),((ta_a0-(ta_a1-1))-(ta_a3-1)))),(((-ta_a0)-(ta_a1-1))-(ta_a3-1)),select((ta_a14-27),select((ta_a14-25),((ta_a0+(ta_a1-1))+ta_a2),(((-ta_a0)+(ta_a1-1))+ta_a2),((ta_a0-(ta_a1-1))+ta_a2)),(((-ta_a0)-(ta_a1-1))+ta_a2),select((ta_a14-29),((ta_a0+(ta_a1-1))-ta_a2),(((-ta_a0)+(ta_a1-1))-ta_a2),select((ta_a14-31),((ta_a0-(ta_a1-1))-ta_a2),(((-ta_a0)-(ta_a1-1))-ta_a2)))))),
  select((ta_a15-15),select((ta_a15-7),select((ta_a15-3),select((ta_a15-1),(((ta_a1-1)+ta_a2)+(ta_a3-1)),(((-(ta_a1-1))+ta_a2)+(ta_a3-1)),(((ta_a1-1)-ta_a2)+(ta_a3-1))),(((-(ta_a1-1))-ta_a2)+(ta_a3-1)),select((ta_a15-5),(((ta_a1-1)+ta_a2)-(ta_a3-1)),(((-(ta_a1-1))+ta_a2)-(ta_a3-1)),(((ta_a1-1)-ta_a2)-(ta_a3-1)))),(((-(ta_a1-1))-ta_a2)-(ta_a3-1)),select((ta_a15-11),select((ta_a15-9),(((ta_a0-1)+ta_a2)+(ta_a3-1)),(((-(ta_a0-1))+ta_a2)+(ta_a3-1)),(((ta_a0-1)-ta_a2)+(ta_a3-1))),(((-(ta_a0-1))-ta_a2)+(ta_a3-1)),select((ta_a15-13),(((ta_a0-1)+ta_a2)-(ta_a3-1)),(((-(ta_a0-1))+ta_a2)-(ta_a3-1)),(((ta_a0-1)-ta_a2)-(ta_a3-1))))),(((-(ta_a0-1))-ta_a2)-(ta_a3-1)),select((ta_a15-23),select((ta_a15-19),select((ta_a15-17),(((ta_a0-1)+(ta_a1-1))+(ta_a3-1)),(((-(ta_a0-1))+(ta_a1-1))+(ta_a3-1)),(((ta_a0-1)-(ta_a1-1))+(ta_a3-1))),(((-(ta_a0-1))-(ta_a1-1))+(ta_a3-1)),select((ta_a15-21),(((ta_a0-1)+(ta_a1-1))-(ta_a3-1)),(((-(ta_a0-1))+(ta_a1-1))-(ta_a3-1)),(((ta_a0-1)-(ta_a1-1))-(ta_a3-1)))),(((-(ta_a0-1))-(ta_a1-1))-(ta_a3-1)),select((ta_a15-27),select((ta_a15-25),(((ta_a0-1)+(ta_a1-1))+ta_a2),(((-(ta_a0-1))+(ta_a1-1))+ta_a2),(((ta_a0-1)-(ta_a1-1))+ta_a2)),(((-(ta_a0-1))-(ta_a1-1))+ta_a2),select((ta_a15-29),(((ta_a0-1)+(ta_a1-1))-ta_a2),(((-(ta_a0-1))+(ta_a1-1))-ta_a2),select((ta_a15-31),(((ta_a0-1)-(ta_a1-1))-ta_a2),(((-(ta_a0-1))-(ta_a1-1))-ta_a2)))))),
  select((ta_a16-15),select((ta_a16-7),select((ta_a16-3),select((ta_a16-1),((ta_a1+(ta_a2-1))+(ta_a3-1)),(((-ta_a1)+(ta_a2-1))+(ta_a3-1)),((ta_a1-(ta_a2-1))+(ta_a3-1))),(((-ta_a1)-(ta_a2-1))+(ta_a3-1)),select((ta_a16-5),((ta_a1+(ta_a2-1))-(ta_a3-1)),(((-ta_a1)+(ta_a2-1))-(ta_a3-1)),((ta_a1-(ta_a2-1))-(ta_a3-1)))),(((-ta_a1)-(ta_a2-1))-(ta_a3-1)),select((ta_a16-11),select((ta_a16-9),((ta_a0+(ta_a2-1))+(ta_a3-1)),(((-ta_a0)+(ta_a2-1))+(ta_a3-1)),((ta_a0-(ta_a2-1))+(ta_a3-1))),(((-ta_a0)-(ta_a2-1))+(ta_a3-1)),select((ta_a16-13),((ta_a0+(ta_a2-1))-(ta_a3-1)),(((-ta_a0)+(ta_a2-1))-(ta_a3-1)),((ta_a0-(ta_a2-1))-(ta_a3-1))))),(((-ta_a0)-(ta_a2-1))-(ta_a3-1)),select((ta_a16-23),select((ta_a16-19),select((ta_a16-17),((ta_a0+ta_a1)+(ta_a3-1)),(((-ta_a0)+ta_a1)+(ta_a3-1)),((ta_a0-ta_a1)+(ta_a3-1))),(((-ta_a0)-ta_a1)+(ta_a3-1)),select((ta_a16-21),((ta_a0+ta_a1)-(ta_a3-1)),(((-ta_a0)+ta_a1)-(ta_a3-1)),((ta_a0-ta_a1)-(ta_a3-1)))),(((-ta_a0)-ta_a1)-(ta_a3-1)),select((ta_a16-27),select((ta_a16-25),((ta_a0+ta_a1)+(ta_a2-1)),(((-ta_a0)+ta_a1)+(ta_a2-1)),((ta_a0-ta_a1)+(ta_a2-1))),(((-ta_a0)-ta_a1)+(ta_a2-1)),select((ta_a16-29),((ta_a0+ta_a1)-(ta_a2-1)),(((-ta_a0)+ta_a1)-(ta_a2-1)),select((ta_a16-31),((ta_a0-ta_a1)-(ta_a2-1)),(((-ta_a0)-ta_a1)-(ta_a2-1))))))),
  select((ta_a17-15),select((ta_a17-7),select((ta_a17-3),select((ta_a17-1),((ta_a1+(ta_a2-1))+(ta_a3-1)),(((-ta_a1)+(ta_a2-1))+(ta_a3-1)),((ta_a1-(ta_a2-1))+(ta_a3-1))),(((-ta_a1)-(ta_a2-1))+(ta_a3-1)),select((ta_a17-5),((ta_a1+(ta_a2-1))-(ta_a3-1)),(((-ta_a1)+(ta_a2-1))-(ta_a3-1)),((ta_a1-(ta_a2-1))-(ta_a3-1)))),(((-ta_a1)-(ta_a2-1))-(ta_a3-1)),select((ta_a17-11),select((ta_a17-9),(((ta_a0-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a0-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a0-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a0-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a17-13),(((ta_a0-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a0-1))+(ta_a2-1))-(ta_a3-1)),(((ta_a0-1)-(ta_a2-1))-(ta_a3-1))))),(((-(ta_a0-1))-(ta_a2-1))-(ta_a3-1)),select((ta_a17-23),select((ta_a17-19),select((ta_a17-17),(((ta_a0-1)+ta_a1)+(ta_a3-1)),(((-(ta_a0-1))+ta_a1)+(ta_a3-1)),(((ta_a0-1)-ta_a1)+(ta_a3-1))),(((-(ta_a0-1))-ta_a1)+(ta_a3-1)),select((ta_a17-21),(((ta_a0-1)+ta_a1)-(ta_a3-1)),(((-(ta_a0-1))+ta_a1)-(ta_a3-1)),(((ta_a0-1)-ta_a1)-(ta_a3-1)))),(((-(ta_a0-1))-ta_a1)-(ta_a3-1)),select((ta_a17-27),select((ta_a17-25),(((ta_a0-1)+ta_a1)+(ta_a2-1)),(((-(ta_a0-1))+ta_a1)+(ta_a2-1)),(((ta_a0-1)-ta_a1)+(ta_a2-1))),(((-(ta_a0-1))-ta_a1)+(ta_a2-1)),select((ta_a17-29),(((ta_a0-1)+ta_a1)-(ta_a2-1)),(((-(ta_a0-1))+ta_a1)-(ta_a2-1)),select((ta_a17-31),(((ta_a0-1)-ta_a1)-(ta_a2-1)),(((-(ta_a0-1))-ta_a1)-(ta_a2-1))))))),
  select((ta_a18-15),select((ta_a18-7),select((ta_a18-3),select((ta_a18-1),(((ta_a1-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a1-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a1-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a1-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a18-5),(((ta_a1-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a1-1))+(ta_a2-1))-(ta_a3-1)),(((ta_a1-1)-(ta_a2-1))-(ta_a3-1)))),(((-(ta_a1-1))-(ta_a2-1))-(ta_a3-1)),select((ta_a18-11),select((ta_a18-9),((ta_a0+(ta_a2-1))+(ta_a3-1)),(((-ta_a0)+(ta_a2-1))+(ta_a3-1)),((ta_a0-(ta_a2-1))+(ta_a3-1))),(((-ta_a0)-(ta_a2-1))+(ta_a3-1)),select((ta_a18-13),((ta_a0+(ta_a2-1))-(ta_a3-1)),(((-ta_a0)+(ta_a2-1))-(ta_a3-1)),((ta_a0-(ta_a2-1))-(ta_a3-1))))),(((-ta_a0)-(ta_a2-1))-(ta_a3-1)),select((ta_a18-23),select((ta_a18-19),select((ta_a18-17),((ta_a0+(ta_a1-1))+(ta_a3-1)),(((-ta_a0)+(ta_a1-1))+(ta_a3-1)),((ta_a0-(ta_a1-1))+(ta_a3-1))),(((-ta_a0)-(ta_a1-1))+(ta_a3-1)),select((ta_a18-21),((ta_a0+(ta_a1-1))-(ta_a3-1)),(((-ta_a0)+(ta_a1-1))-(ta_a3-1)),((ta_a0-(ta_a1-1))-(ta_a3-1)))),(((-ta_a0)-(ta_a1-1))-(ta_a3-1)),select((ta_a18-27),select((ta_a18-25),((ta_a0+(ta_a1-1))+(ta_a2-1)),(((-ta_a0)+(ta_a1-1))+(ta_a2-1)),((ta_a0-(ta_a1-1))+(ta_a2-1))),(((-ta_a0)-(ta_a1-1))+(ta_a2-1)),select((ta_a18-29),((ta_a0+(ta_a1-1))-(ta_a2-1)),(((-ta_a0)+(ta_a1-1))-(ta_a2-1)),select((ta_a18-31),((ta_a0-(ta_a1-1))-(ta_a2-1)),(((-ta_a0)-(ta_a1-1))-(ta_a2-1))))))),
  select((ta_a19-15),select((ta_a19-7),select((ta_a19-3),select((ta_a19-1),(((ta_a1-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a1-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a1-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a1-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a19-5),(((ta_a1-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a1-1))+(ta_a2-1))-(ta_a3-1)),(((ta_a1-1)-(ta_a2-1))-(ta_a3-1)))),(((-(ta_a1-1))-(ta_a2-1))-(ta_a3-1)),select((ta_a19-11),select((ta_a19-9),(((ta_a0-1)+(ta_a2-1))+(ta_a3-1)),(((-(ta_a0-1))+(ta_a2-1))+(ta_a3-1)),(((ta_a0-1)-(ta_a2-1))+(ta_a3-1))),(((-(ta_a0-1))-(ta_a2-1))+(ta_a3-1)),select((ta_a19-13),(((ta_a0-1)+(ta_a2-1))-(ta_a3-1)),(((-(ta_a0-1))+(ta_a2-1))-(ta_a3-1)),(((ta_a0-1)-(ta_a2-1))-(ta_a3-1))))),(((-(ta_a0-1))-(ta_a2-1))-(ta_a3-1)),select((ta_a19-23),select((ta_a19-19),select((ta_a19-17),(((ta_a0-1)+(ta_a1-1))+(ta_a3-1)),(((-(ta_a0-1))+(ta_a1-1))+(ta_a3-1)),(((ta_a0-1)-(ta_a1-1))+(ta_a3-1))),(((-(ta_a0-1))-(ta_a1-1))+(ta_a3-1)),select((ta_a19-21),(((ta_a0-1)+(ta_a1-1))-(ta_a3-1)),(((-(ta_a0-1))+(ta_a1-1))-(ta_a3-1)),(((ta_a0-1)-(ta_a1-1))-(ta_a3-1)))),(((-(ta_a0-1))-(ta_a1-1))-(ta_a3-1)),select((ta_a19-27),select((ta_a19-25),(((ta_a0-1)+(ta_a1-1))+(ta_a2-1)),(((-(ta_a0-1))+(ta_a1-1))+(ta_a2-1)),(((ta_a0-1)-(ta_a1-1))+(ta_a2-1))),(((-(ta_a0-1))-(ta_a1-1))+(ta_a2-1)),select((ta_a19-29),(((ta_a0-1)+(ta_a1-1))-(ta_a2-1)),(((-(ta_a0-1))+(ta_a1-1))-(ta_a2-1)),select((ta_a19-31),(((ta_a0-1)-(ta_a1-1))-(ta_a2-1)),(((-(ta_a0-1))-(ta_a1-1))-(ta_a2-1))))))))
}
#declare ta_n70 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9, ta_a10, ta_a11, ta_a12, ta_a13) {
  ta_n71(ta_a0,ta_a1,ta_a2,ta_a3,mod(mod((((34*(ta_a6+ta_a4))+10)*(ta_a6+ta_a4)),289),32),mod(mod((((34*(ta_a8+ta_a4))+10)*(ta_a8+ta_a4)),289),32),mod(mod((((34*(ta_a7+ta_a4))+10)*(ta_a7+ta_a4)),289),32),mod(mod((((34*(ta_a9+ta_a4))+10)*(ta_a9+ta_a4)),289),32),mod(mod((((34*(ta_a10+ta_a4))+10)*(ta_a10+ta_a4)),289),32),mod(mod((((34*(ta_a12+ta_a4))+10)*(ta_a12+ta_a4)),289),32),mod(mod((((34*(ta_a11+ta_a4))+10)*(ta_a11+ta_a4)),289),32),mod(mod((((34*(ta_a13+ta_a4))+10)*(ta_a13+ta_a4)),289),32),mod(mod((((34*(ta_a6+ta_a5))+10)*(ta_a6+ta_a5)),289),32),mod(mod((((34*(ta_a8+ta_a5))+10)*(ta_a8+ta_a5)),289),32),mod(mod((((34*(ta_a7+ta_a5))+10)*(ta_a7+ta_a5)),289),32),mod(mod((((34*(ta_a9+ta_a5))+10)*(ta_a9+ta_a5)),289),32),mod(mod((((34*(ta_a10+ta_a5))+10)*(ta_a10+ta_a5)),289),32),mod(mod((((34*(ta_a12+ta_a5))+10)*(ta_a12+ta_a5)),289),32),mod(mod((((34*(ta_a11+ta_a5))+10)*(ta_a11+ta_a5)),289),32),mod(mod((((34*(ta_a13+ta_a5))+10)*(ta_a13+ta_a5)),289),32))
}
#declare ta_n69 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8, ta_a9) {
  ta_n70(ta_a0,ta_a1,ta_a2,ta_a3,ta_a4,ta_a5,mod((((34*ta_a6)+10)*ta_a6),289),mod((((34*ta_a7)+10)*ta_a7),289),mod((((34*ta_a8)+10)*ta_a8),289),mod((((34*ta_a9)+10)*ta_a9),289),mod((((34*ta_a6)+44)*(ta_a6+1)),289),mod((((34*ta_a7)+44)*(ta_a7+1)),289),mod((((34*ta_a8)+44)*(ta_a8+1)),289),mod((((34*ta_a9)+44)*(ta_a9+1)),289))
}
#declare ta_n68 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8) {
  ta_n69(ta_a0,ta_a1,ta_a2,ta_a3,ta_a5,ta_a6,(mod((((34*ta_a7)+10)*ta_a7),289)+ta_a4),(mod((((34*ta_a7)+44)*(ta_a7+1)),289)+ta_a4),(mod((((34*ta_a8)+10)*ta_a8),289)+ta_a4),(mod((((34*ta_a8)+44)*(ta_a8+1)),289)+ta_a4))
}
#declare ta_n67 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6, ta_a7, ta_a8) {
  ta_n68(ta_a0,ta_a1,ta_a2,ta_a3,ta_a6,ta_a7,mod((ta_a7+1),ta_a8),(mod((((34*ta_a4)+10)*ta_a4),289)+ta_a5),(mod((((34*ta_a4)+44)*(ta_a4+1)),289)+ta_a5))
}
#declare ta_sn66 = function(ta_a0, ta_a1, ta_a2, ta_a3, ta_a4, ta_a5, ta_a6) {
  ta_n67((ta_a0-floor(ta_a0)),(ta_a1-floor(ta_a1)),(ta_a2-floor(ta_a2)),(ta_a3-floor(ta_a3)),mod((floor(mod(ta_a0,289))+ta_a4),289),mod((floor(mod(ta_a1,289))+ta_a4),289),mod((floor(mod(ta_a2,289))+ta_a4),289),mod((floor(mod(ta_a3,ta_a5))+ta_a6),ta_a5),ta_a5)
}
// fbm 4-D, seed 0
#declare ta_fb76 = function(ta_a0, ta_a1, ta_a2, ta_a3) {
  (((((((ta_sn66(ta_a0,ta_a1,ta_a2,ta_a3,289,3,3))
  +(0.5*ta_sn66((ta_a0*2),(ta_a1*2),(ta_a2*2),(ta_a3*2),290,3,4)))
  +(0.25*ta_sn66((ta_a0*4),(ta_a1*4),(ta_a2*4),(ta_a3*4),291,3,5)))
  +(0.125*ta_sn66((ta_a0*8),(ta_a1*8),(ta_a2*8),(ta_a3*8),292,3,3)))
  +(0.0625*ta_sn66((ta_a0*16),(ta_a1*16),(ta_a2*16),(ta_a3*16),293,3,4)))
  +(0.03125*ta_sn66((ta_a0*32),(ta_a1*32),(ta_a2*32),(ta_a3*32),294,3,5)))
  +(0.015625*ta_sn66((ta_a0*64),(ta_a1*64),(ta_a2*64),(ta_a3*64),295,3,3)))
}
// texture value
#declare ta_value = function(x, y, z) {
  ta_ss65(0.45,0.95,(0.5+(0.8*ta_fb76(((x*2)+0.3),((y*2)+0.1),((z*2)+0.37),0.75))))
}
// colour channel
#declare ta_c79 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((0.3*ta_a1)+0.2),select((ta_a0-2),((0.44999999999999996*ta_a1)+0.5),((0.050000000000000044*ta_a1)+0.95)))
}
#declare ta_c78 = function(ta_a0, ta_a1) {
  ta_c79(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c77 = function(ta_a0) {
  ta_c78(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_r = function(x, y, z) {
  ta_c77((3*min(max(ta_ss65(0.45,0.95,(0.5+(0.8*ta_fb76(((x*2)+0.3),((y*2)+0.1),((z*2)+0.37),0.75)))),0),1)))
}
// colour channel
#declare ta_c82 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((0.25*ta_a1)+0.4),select((ta_a0-2),((0.29999999999999993*ta_a1)+0.65),((0.050000000000000044*ta_a1)+0.95)))
}
#declare ta_c81 = function(ta_a0, ta_a1) {
  ta_c82(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c80 = function(ta_a0) {
  ta_c81(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_g = function(x, y, z) {
  ta_c80((3*min(max(ta_ss65(0.45,0.95,(0.5+(0.8*ta_fb76(((x*2)+0.3),((y*2)+0.1),((z*2)+0.37),0.75)))),0),1)))
}
// colour channel
#declare ta_c85 = function(ta_a0, ta_a1) {
  select((ta_a0-1),((0.050000000000000044*ta_a1)+0.85),select((ta_a0-2),((0.06999999999999995*ta_a1)+0.9),((0.030000000000000027*ta_a1)+0.97)))
}
#declare ta_c84 = function(ta_a0, ta_a1) {
  ta_c85(ta_a1,
  (ta_a0-ta_a1))
}
#declare ta_c83 = function(ta_a0) {
  ta_c84(ta_a0,
  min(floor(ta_a0),2))
}
#declare ta_b = function(x, y, z) {
  ta_c83((3*min(max(ta_ss65(0.45,0.95,(0.5+(0.8*ta_fb76(((x*2)+0.3),((y*2)+0.1),((z*2)+0.37),0.75)))),0),1)))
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
