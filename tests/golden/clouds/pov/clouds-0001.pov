// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0.25 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with clouds__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   clouds_pigment(T): macro, the colour as a pigment:
//       pigment { clouds_pigment(0.5) }
//   clouds_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { clouds_transmit(0.5) }
//   clouds_normal(T): macro, the value as bumps:
//       normal { clouds_normal(0.5) 0.5 }
//   clouds_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { clouds_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   clouds_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = clouds_function(0.5, 0);
//   clouds_value(x, y, z), clouds_r(x, y, z),
//   clouds_g(x, y, z), clouds_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   clouds__inc: declared by the file, which may be included more than once
// (Earlier includes declared clouds_pigment and clouds_normal as objects at the
// ntime when the file was included; write clouds_pigment(ntime) for those now.)
// Media: density { clouds_pigment(T) } fails (a density is not a pigment); use
// clouds_density(T) or the value under a colour map of one's own:
//   #declare F = clouds_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (clouds__inc)
#declare clouds__inc = 1;
// signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the
// seed mod wp
#declare clouds__c73 = function(clouds__a1, clouds__a2, clouds__a3) {
  ((clouds__a1+(clouds__a2*(clouds__a3-clouds__a1)))*0.64)
}
#declare clouds__c72 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6) {
  clouds__c73((clouds__a2+(clouds__a3*(clouds__a4-clouds__a2))),
  (((clouds__a1*clouds__a1)*clouds__a1)*((clouds__a1*((clouds__a1*6)-15))+10)),
  (clouds__a5+(clouds__a3*(clouds__a6-clouds__a5))))
}
#declare clouds__c71 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9, clouds__a10, clouds__a11) {
  clouds__c72(clouds__a2,
  (clouds__a3+(clouds__a4*(clouds__a5-clouds__a3))),
  (((clouds__a1*clouds__a1)*clouds__a1)*((clouds__a1*((clouds__a1*6)-15))+10)),
  (clouds__a6+(clouds__a4*(clouds__a7-clouds__a6))),
  (clouds__a8+(clouds__a4*(clouds__a9-clouds__a8))),
  (clouds__a10+(clouds__a4*(clouds__a11-clouds__a10))))
}
#declare clouds__c70 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9, clouds__a10, clouds__a11, clouds__a12, clouds__a13, clouds__a14, clouds__a15, clouds__a16,
    clouds__a17, clouds__a18, clouds__a19, clouds__a20) {
  clouds__c71(clouds__a2,
  clouds__a3,
  (clouds__a4+(clouds__a5*(clouds__a6-clouds__a4))),
  (((clouds__a1*clouds__a1)*clouds__a1)*((clouds__a1*((clouds__a1*6)-15))+10)),
  (clouds__a7+(clouds__a5*(clouds__a8-clouds__a7))),
  (clouds__a9+(clouds__a5*(clouds__a10-clouds__a9))),
  (clouds__a11+(clouds__a5*(clouds__a12-clouds__a11))),
  (clouds__a13+(clouds__a5*(clouds__a14-clouds__a13))),
  (clouds__a15+(clouds__a5*(clouds__a16-clouds__a15))),
  (clouds__a17+(clouds__a5*(clouds__a18-clouds__a17))),
  (clouds__a19+(clouds__a5*(clouds__a20-clouds__a19))))
}
#declare clouds__c69 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9, clouds__a10, clouds__a11, clouds__a12, clouds__a13, clouds__a14, clouds__a15, clouds__a16,
    clouds__a17, clouds__a18, clouds__a19, clouds__a20, clouds__a21, clouds__a22, clouds__a23, clouds__a24) {
  clouds__c70(clouds__a2,
  clouds__a3,
  clouds__a4,
  select((clouds__a1-16),select((clouds__a1-8),select((clouds__a1-4),select((clouds__a1-2),select((clouds__a1-1),
      ((clouds__a2+clouds__a3)+clouds__a4),((clouds__a3-clouds__a2)+clouds__a4)),select((clouds__a1-3),
      ((clouds__a2-clouds__a3)+clouds__a4),(((-clouds__a2)-clouds__a3)+clouds__a4))),select((clouds__a1-6),
      select((clouds__a1-5),((clouds__a2+clouds__a3)-clouds__a4),((clouds__a3-clouds__a2)-clouds__a4)),
      select((clouds__a1-7),((clouds__a2-clouds__a3)-clouds__a4),(((-clouds__a2)-clouds__a3)-clouds__a4)))),
      select((clouds__a1-12),select((clouds__a1-10),select((clouds__a1-9),((clouds__a5+clouds__a3)+clouds__a4),
      ((clouds__a3-clouds__a5)+clouds__a4)),select((clouds__a1-11),((clouds__a5-clouds__a3)+clouds__a4),
      (((-clouds__a5)-clouds__a3)+clouds__a4))),select((clouds__a1-14),select((clouds__a1-13),
      ((clouds__a5+clouds__a3)-clouds__a4),((clouds__a3-clouds__a5)-clouds__a4)),select((clouds__a1-15),
      ((clouds__a5-clouds__a3)-clouds__a4),(((-clouds__a5)-clouds__a3)-clouds__a4))))),select((clouds__a1-24),
      select((clouds__a1-20),select((clouds__a1-18),select((clouds__a1-17),((clouds__a5+clouds__a2)+clouds__a4),
      ((clouds__a2-clouds__a5)+clouds__a4)),select((clouds__a1-19),((clouds__a5-clouds__a2)+clouds__a4),
      (((-clouds__a5)-clouds__a2)+clouds__a4))),select((clouds__a1-22),select((clouds__a1-21),
      ((clouds__a5+clouds__a2)-clouds__a4),((clouds__a2-clouds__a5)-clouds__a4)),select((clouds__a1-23),
      ((clouds__a5-clouds__a2)-clouds__a4),(((-clouds__a5)-clouds__a2)-clouds__a4)))),select((clouds__a1-28),
      select((clouds__a1-26),select((clouds__a1-25),((clouds__a5+clouds__a2)+clouds__a3),
      ((clouds__a2-clouds__a5)+clouds__a3)),select((clouds__a1-27),((clouds__a5-clouds__a2)+clouds__a3),
      (((-clouds__a5)-clouds__a2)+clouds__a3))),select((clouds__a1-30),select((clouds__a1-29),
      ((clouds__a5+clouds__a2)-clouds__a3),((clouds__a2-clouds__a5)-clouds__a3)),select((clouds__a1-31),
      ((clouds__a5-clouds__a2)-clouds__a3),(((-clouds__a5)-clouds__a2)-clouds__a3)))))),
  (((clouds__a5*clouds__a5)*clouds__a5)*((clouds__a5*((clouds__a5*6)-15))+10)),
  select((clouds__a6-16),select((clouds__a6-8),select((clouds__a6-4),select((clouds__a6-2),select((clouds__a6-1),
      ((clouds__a2+clouds__a3)+clouds__a4),((clouds__a3-clouds__a2)+clouds__a4)),select((clouds__a6-3),
      ((clouds__a2-clouds__a3)+clouds__a4),(((-clouds__a2)-clouds__a3)+clouds__a4))),select((clouds__a6-6),
      select((clouds__a6-5),((clouds__a2+clouds__a3)-clouds__a4),((clouds__a3-clouds__a2)-clouds__a4)),
      select((clouds__a6-7),((clouds__a2-clouds__a3)-clouds__a4),(((-clouds__a2)-clouds__a3)-clouds__a4)))),
      select((clouds__a6-12),select((clouds__a6-10),select((clouds__a6-9),((clouds__a7+clouds__a3)+clouds__a4),
      ((clouds__a3-clouds__a7)+clouds__a4)),select((clouds__a6-11),((clouds__a7-clouds__a3)+clouds__a4),
      (((-clouds__a7)-clouds__a3)+clouds__a4))),select((clouds__a6-14),select((clouds__a6-13),
      ((clouds__a7+clouds__a3)-clouds__a4),((clouds__a3-clouds__a7)-clouds__a4)),select((clouds__a6-15),
      ((clouds__a7-clouds__a3)-clouds__a4),(((-clouds__a7)-clouds__a3)-clouds__a4))))),select((clouds__a6-24),
      select((clouds__a6-20),select((clouds__a6-18),select((clouds__a6-17),((clouds__a7+clouds__a2)+clouds__a4),
      ((clouds__a2-clouds__a7)+clouds__a4)),select((clouds__a6-19),((clouds__a7-clouds__a2)+clouds__a4),
      (((-clouds__a7)-clouds__a2)+clouds__a4))),select((clouds__a6-22),select((clouds__a6-21),
      ((clouds__a7+clouds__a2)-clouds__a4),((clouds__a2-clouds__a7)-clouds__a4)),select((clouds__a6-23),
      ((clouds__a7-clouds__a2)-clouds__a4),(((-clouds__a7)-clouds__a2)-clouds__a4)))),select((clouds__a6-28),
      select((clouds__a6-26),select((clouds__a6-25),((clouds__a7+clouds__a2)+clouds__a3),
      ((clouds__a2-clouds__a7)+clouds__a3)),select((clouds__a6-27),((clouds__a7-clouds__a2)+clouds__a3),
      (((-clouds__a7)-clouds__a2)+clouds__a3))),select((clouds__a6-30),select((clouds__a6-29),
      ((clouds__a7+clouds__a2)-clouds__a3),((clouds__a2-clouds__a7)-clouds__a3)),select((clouds__a6-31),
      ((clouds__a7-clouds__a2)-clouds__a3),(((-clouds__a7)-clouds__a2)-clouds__a3)))))),
  select((clouds__a8-16),select((clouds__a8-8),select((clouds__a8-4),select((clouds__a8-2),select((clouds__a8-1),
      ((clouds__a9+clouds__a3)+clouds__a4),((clouds__a3-clouds__a9)+clouds__a4)),select((clouds__a8-3),
      ((clouds__a9-clouds__a3)+clouds__a4),(((-clouds__a9)-clouds__a3)+clouds__a4))),select((clouds__a8-6),
      select((clouds__a8-5),((clouds__a9+clouds__a3)-clouds__a4),((clouds__a3-clouds__a9)-clouds__a4)),
      select((clouds__a8-7),((clouds__a9-clouds__a3)-clouds__a4),(((-clouds__a9)-clouds__a3)-clouds__a4)))),
      select((clouds__a8-12),select((clouds__a8-10),select((clouds__a8-9),((clouds__a5+clouds__a3)+clouds__a4),
      ((clouds__a3-clouds__a5)+clouds__a4)),select((clouds__a8-11),((clouds__a5-clouds__a3)+clouds__a4),
      (((-clouds__a5)-clouds__a3)+clouds__a4))),select((clouds__a8-14),select((clouds__a8-13),
      ((clouds__a5+clouds__a3)-clouds__a4),((clouds__a3-clouds__a5)-clouds__a4)),select((clouds__a8-15),
      ((clouds__a5-clouds__a3)-clouds__a4),(((-clouds__a5)-clouds__a3)-clouds__a4))))),select((clouds__a8-24),
      select((clouds__a8-20),select((clouds__a8-18),select((clouds__a8-17),((clouds__a5+clouds__a9)+clouds__a4),
      ((clouds__a9-clouds__a5)+clouds__a4)),select((clouds__a8-19),((clouds__a5-clouds__a9)+clouds__a4),
      (((-clouds__a5)-clouds__a9)+clouds__a4))),select((clouds__a8-22),select((clouds__a8-21),
      ((clouds__a5+clouds__a9)-clouds__a4),((clouds__a9-clouds__a5)-clouds__a4)),select((clouds__a8-23),
      ((clouds__a5-clouds__a9)-clouds__a4),(((-clouds__a5)-clouds__a9)-clouds__a4)))),select((clouds__a8-28),
      select((clouds__a8-26),select((clouds__a8-25),((clouds__a5+clouds__a9)+clouds__a3),
      ((clouds__a9-clouds__a5)+clouds__a3)),select((clouds__a8-27),((clouds__a5-clouds__a9)+clouds__a3),
      (((-clouds__a5)-clouds__a9)+clouds__a3))),select((clouds__a8-30),select((clouds__a8-29),
      ((clouds__a5+clouds__a9)-clouds__a3),((clouds__a9-clouds__a5)-clouds__a3)),select((clouds__a8-31),
      ((clouds__a5-clouds__a9)-clouds__a3),(((-clouds__a5)-clouds__a9)-clouds__a3)))))),
  select((clouds__a10-16),select((clouds__a10-8),select((clouds__a10-4),select((clouds__a10-2),select((clouds__a10-1),
      ((clouds__a9+clouds__a3)+clouds__a4),((clouds__a3-clouds__a9)+clouds__a4)),select((clouds__a10-3),
      ((clouds__a9-clouds__a3)+clouds__a4),(((-clouds__a9)-clouds__a3)+clouds__a4))),select((clouds__a10-6),
      select((clouds__a10-5),((clouds__a9+clouds__a3)-clouds__a4),((clouds__a3-clouds__a9)-clouds__a4)),
      select((clouds__a10-7),((clouds__a9-clouds__a3)-clouds__a4),(((-clouds__a9)-clouds__a3)-clouds__a4)))),
      select((clouds__a10-12),select((clouds__a10-10),select((clouds__a10-9),((clouds__a7+clouds__a3)+clouds__a4),
      ((clouds__a3-clouds__a7)+clouds__a4)),select((clouds__a10-11),((clouds__a7-clouds__a3)+clouds__a4),
      (((-clouds__a7)-clouds__a3)+clouds__a4))),select((clouds__a10-14),select((clouds__a10-13),
      ((clouds__a7+clouds__a3)-clouds__a4),((clouds__a3-clouds__a7)-clouds__a4)),select((clouds__a10-15),
      ((clouds__a7-clouds__a3)-clouds__a4),(((-clouds__a7)-clouds__a3)-clouds__a4))))),select((clouds__a10-24),
      select((clouds__a10-20),select((clouds__a10-18),select((clouds__a10-17),((clouds__a7+clouds__a9)+clouds__a4),
      ((clouds__a9-clouds__a7)+clouds__a4)),select((clouds__a10-19),((clouds__a7-clouds__a9)+clouds__a4),
      (((-clouds__a7)-clouds__a9)+clouds__a4))),select((clouds__a10-22),select((clouds__a10-21),
      ((clouds__a7+clouds__a9)-clouds__a4),((clouds__a9-clouds__a7)-clouds__a4)),select((clouds__a10-23),
      ((clouds__a7-clouds__a9)-clouds__a4),(((-clouds__a7)-clouds__a9)-clouds__a4)))),select((clouds__a10-28),
      select((clouds__a10-26),select((clouds__a10-25),((clouds__a7+clouds__a9)+clouds__a3),
      ((clouds__a9-clouds__a7)+clouds__a3)),select((clouds__a10-27),((clouds__a7-clouds__a9)+clouds__a3),
      (((-clouds__a7)-clouds__a9)+clouds__a3))),select((clouds__a10-30),select((clouds__a10-29),
      ((clouds__a7+clouds__a9)-clouds__a3),((clouds__a9-clouds__a7)-clouds__a3)),select((clouds__a10-31),
      ((clouds__a7-clouds__a9)-clouds__a3),(((-clouds__a7)-clouds__a9)-clouds__a3)))))),
  select((clouds__a11-16),select((clouds__a11-8),select((clouds__a11-4),select((clouds__a11-2),select((clouds__a11-1),
      ((clouds__a2+clouds__a12)+clouds__a4),((clouds__a12-clouds__a2)+clouds__a4)),select((clouds__a11-3),
      ((clouds__a2-clouds__a12)+clouds__a4),(((-clouds__a2)-clouds__a12)+clouds__a4))),select((clouds__a11-6),
      select((clouds__a11-5),((clouds__a2+clouds__a12)-clouds__a4),((clouds__a12-clouds__a2)-clouds__a4)),
      select((clouds__a11-7),((clouds__a2-clouds__a12)-clouds__a4),(((-clouds__a2)-clouds__a12)-clouds__a4)))),
      select((clouds__a11-12),select((clouds__a11-10),select((clouds__a11-9),((clouds__a5+clouds__a12)+clouds__a4),
      ((clouds__a12-clouds__a5)+clouds__a4)),select((clouds__a11-11),((clouds__a5-clouds__a12)+clouds__a4),
      (((-clouds__a5)-clouds__a12)+clouds__a4))),select((clouds__a11-14),select((clouds__a11-13),
      ((clouds__a5+clouds__a12)-clouds__a4),((clouds__a12-clouds__a5)-clouds__a4)),select((clouds__a11-15),
      ((clouds__a5-clouds__a12)-clouds__a4),(((-clouds__a5)-clouds__a12)-clouds__a4))))),select((clouds__a11-24),
      select((clouds__a11-20),select((clouds__a11-18),select((clouds__a11-17),((clouds__a5+clouds__a2)+clouds__a4),
      ((clouds__a2-clouds__a5)+clouds__a4)),select((clouds__a11-19),((clouds__a5-clouds__a2)+clouds__a4),
      (((-clouds__a5)-clouds__a2)+clouds__a4))),select((clouds__a11-22),select((clouds__a11-21),
      ((clouds__a5+clouds__a2)-clouds__a4),((clouds__a2-clouds__a5)-clouds__a4)),select((clouds__a11-23),
      ((clouds__a5-clouds__a2)-clouds__a4),(((-clouds__a5)-clouds__a2)-clouds__a4)))),select((clouds__a11-28),
      select((clouds__a11-26),select((clouds__a11-25),((clouds__a5+clouds__a2)+clouds__a12),
      ((clouds__a2-clouds__a5)+clouds__a12)),select((clouds__a11-27),((clouds__a5-clouds__a2)+clouds__a12),
      (((-clouds__a5)-clouds__a2)+clouds__a12))),select((clouds__a11-30),select((clouds__a11-29),
      ((clouds__a5+clouds__a2)-clouds__a12),((clouds__a2-clouds__a5)-clouds__a12)),select((clouds__a11-31),
      ((clouds__a5-clouds__a2)-clouds__a12),(((-clouds__a5)-clouds__a2)-clouds__a12)))))),
  select((clouds__a13-16),select((clouds__a13-8),select((clouds__a13-4),select((clouds__a13-2),select((clouds__a13-1),
      ((clouds__a2+clouds__a12)+clouds__a4),((clouds__a12-clouds__a2)+clouds__a4)),select((clouds__a13-3),
      ((clouds__a2-clouds__a12)+clouds__a4),(((-clouds__a2)-clouds__a12)+clouds__a4))),select((clouds__a13-6),
      select((clouds__a13-5),((clouds__a2+clouds__a12)-clouds__a4),((clouds__a12-clouds__a2)-clouds__a4)),
      select((clouds__a13-7),((clouds__a2-clouds__a12)-clouds__a4),(((-clouds__a2)-clouds__a12)-clouds__a4)))),
      select((clouds__a13-12),select((clouds__a13-10),select((clouds__a13-9),((clouds__a7+clouds__a12)+clouds__a4),
      ((clouds__a12-clouds__a7)+clouds__a4)),select((clouds__a13-11),((clouds__a7-clouds__a12)+clouds__a4),
      (((-clouds__a7)-clouds__a12)+clouds__a4))),select((clouds__a13-14),select((clouds__a13-13),
      ((clouds__a7+clouds__a12)-clouds__a4),((clouds__a12-clouds__a7)-clouds__a4)),select((clouds__a13-15),
      ((clouds__a7-clouds__a12)-clouds__a4),(((-clouds__a7)-clouds__a12)-clouds__a4))))),select((clouds__a13-24),
      select((clouds__a13-20),select((clouds__a13-18),select((clouds__a13-17),((clouds__a7+clouds__a2)+clouds__a4),
      ((clouds__a2-clouds__a7)+clouds__a4)),select((clouds__a13-19),((clouds__a7-clouds__a2)+clouds__a4),
      (((-clouds__a7)-clouds__a2)+clouds__a4))),select((clouds__a13-22),select((clouds__a13-21),
      ((clouds__a7+clouds__a2)-clouds__a4),((clouds__a2-clouds__a7)-clouds__a4)),select((clouds__a13-23),
      ((clouds__a7-clouds__a2)-clouds__a4),(((-clouds__a7)-clouds__a2)-clouds__a4)))),select((clouds__a13-28),
      select((clouds__a13-26),select((clouds__a13-25),((clouds__a7+clouds__a2)+clouds__a12),
      ((clouds__a2-clouds__a7)+clouds__a12)),select((clouds__a13-27),((clouds__a7-clouds__a2)+clouds__a12),
      (((-clouds__a7)-clouds__a2)+clouds__a12))),select((clouds__a13-30),select((clouds__a13-29),
      ((clouds__a7+clouds__a2)-clouds__a12),((clouds__a2-clouds__a7)-clouds__a12)),select((clouds__a13-31),
      ((clouds__a7-clouds__a2)-clouds__a12),(((-clouds__a7)-clouds__a2)-clouds__a12)))))),
  select((clouds__a14-16),select((clouds__a14-8),select((clouds__a14-4),select((clouds__a14-2),select((clouds__a14-1),
      ((clouds__a9+clouds__a12)+clouds__a4),((clouds__a12-clouds__a9)+clouds__a4)),select((clouds__a14-3),
      ((clouds__a9-clouds__a12)+clouds__a4),(((-clouds__a9)-clouds__a12)+clouds__a4))),select((clouds__a14-6),
      select((clouds__a14-5),((clouds__a9+clouds__a12)-clouds__a4),((clouds__a12-clouds__a9)-clouds__a4)),
      select((clouds__a14-7),((clouds__a9-clouds__a12)-clouds__a4),(((-clouds__a9)-clouds__a12)-clouds__a4)))),
      select((clouds__a14-12),select((clouds__a14-10),select((clouds__a14-9),((clouds__a5+clouds__a12)+clouds__a4),
      ((clouds__a12-clouds__a5)+clouds__a4)),select((clouds__a14-11),((clouds__a5-clouds__a12)+clouds__a4),
      (((-clouds__a5)-clouds__a12)+clouds__a4))),select((clouds__a14-14),select((clouds__a14-13),
      ((clouds__a5+clouds__a12)-clouds__a4),((clouds__a12-clouds__a5)-clouds__a4)),select((clouds__a14-15),
      ((clouds__a5-clouds__a12)-clouds__a4),(((-clouds__a5)-clouds__a12)-clouds__a4))))),select((clouds__a14-24),
      select((clouds__a14-20),select((clouds__a14-18),select((clouds__a14-17),((clouds__a5+clouds__a9)+clouds__a4),
      ((clouds__a9-clouds__a5)+clouds__a4)),select((clouds__a14-19),((clouds__a5-clouds__a9)+clouds__a4),
      (((-clouds__a5)-clouds__a9)+clouds__a4))),select((clouds__a14-22),select((clouds__a14-21),
      ((clouds__a5+clouds__a9)-clouds__a4),((clouds__a9-clouds__a5)-clouds__a4)),select((clouds__a14-23),
      ((clouds__a5-clouds__a9)-clouds__a4),(((-clouds__a5)-clouds__a9)-clouds__a4)))),select((clouds__a14-28),
      select((clouds__a14-26),select((clouds__a14-25),((clouds__a5+clouds__a9)+clouds__a12),
      ((clouds__a9-clouds__a5)+clouds__a12)),select((clouds__a14-27),((clouds__a5-clouds__a9)+clouds__a12),
      (((-clouds__a5)-clouds__a9)+clouds__a12))),select((clouds__a14-30),select((clouds__a14-29),
      ((clouds__a5+clouds__a9)-clouds__a12),((clouds__a9-clouds__a5)-clouds__a12)),select((clouds__a14-31),
      ((clouds__a5-clouds__a9)-clouds__a12),(((-clouds__a5)-clouds__a9)-clouds__a12)))))),
  select((clouds__a15-16),select((clouds__a15-8),select((clouds__a15-4),select((clouds__a15-2),select((clouds__a15-1),
      ((clouds__a9+clouds__a12)+clouds__a4),((clouds__a12-clouds__a9)+clouds__a4)),select((clouds__a15-3),
      ((clouds__a9-clouds__a12)+clouds__a4),(((-clouds__a9)-clouds__a12)+clouds__a4))),select((clouds__a15-6),
      select((clouds__a15-5),((clouds__a9+clouds__a12)-clouds__a4),((clouds__a12-clouds__a9)-clouds__a4)),
      select((clouds__a15-7),((clouds__a9-clouds__a12)-clouds__a4),(((-clouds__a9)-clouds__a12)-clouds__a4)))),
      select((clouds__a15-12),select((clouds__a15-10),select((clouds__a15-9),((clouds__a7+clouds__a12)+clouds__a4),
      ((clouds__a12-clouds__a7)+clouds__a4)),select((clouds__a15-11),((clouds__a7-clouds__a12)+clouds__a4),
      (((-clouds__a7)-clouds__a12)+clouds__a4))),select((clouds__a15-14),select((clouds__a15-13),
      ((clouds__a7+clouds__a12)-clouds__a4),((clouds__a12-clouds__a7)-clouds__a4)),select((clouds__a15-15),
      ((clouds__a7-clouds__a12)-clouds__a4),(((-clouds__a7)-clouds__a12)-clouds__a4))))),select((clouds__a15-24),
      select((clouds__a15-20),select((clouds__a15-18),select((clouds__a15-17),((clouds__a7+clouds__a9)+clouds__a4),
      ((clouds__a9-clouds__a7)+clouds__a4)),select((clouds__a15-19),((clouds__a7-clouds__a9)+clouds__a4),
      (((-clouds__a7)-clouds__a9)+clouds__a4))),select((clouds__a15-22),select((clouds__a15-21),
      ((clouds__a7+clouds__a9)-clouds__a4),((clouds__a9-clouds__a7)-clouds__a4)),select((clouds__a15-23),
      ((clouds__a7-clouds__a9)-clouds__a4),(((-clouds__a7)-clouds__a9)-clouds__a4)))),select((clouds__a15-28),
      select((clouds__a15-26),select((clouds__a15-25),((clouds__a7+clouds__a9)+clouds__a12),
      ((clouds__a9-clouds__a7)+clouds__a12)),select((clouds__a15-27),((clouds__a7-clouds__a9)+clouds__a12),
      (((-clouds__a7)-clouds__a9)+clouds__a12))),select((clouds__a15-30),select((clouds__a15-29),
      ((clouds__a7+clouds__a9)-clouds__a12),((clouds__a9-clouds__a7)-clouds__a12)),select((clouds__a15-31),
      ((clouds__a7-clouds__a9)-clouds__a12),(((-clouds__a7)-clouds__a9)-clouds__a12)))))),
  select((clouds__a16-16),select((clouds__a16-8),select((clouds__a16-4),select((clouds__a16-2),select((clouds__a16-1),
      ((clouds__a2+clouds__a3)+clouds__a17),((clouds__a3-clouds__a2)+clouds__a17)),select((clouds__a16-3),
      ((clouds__a2-clouds__a3)+clouds__a17),(((-clouds__a2)-clouds__a3)+clouds__a17))),select((clouds__a16-6),
      select((clouds__a16-5),((clouds__a2+clouds__a3)-clouds__a17),((clouds__a3-clouds__a2)-clouds__a17)),
      select((clouds__a16-7),((clouds__a2-clouds__a3)-clouds__a17),(((-clouds__a2)-clouds__a3)-clouds__a17)))),
      select((clouds__a16-12),select((clouds__a16-10),select((clouds__a16-9),((clouds__a5+clouds__a3)+clouds__a17),
      ((clouds__a3-clouds__a5)+clouds__a17)),select((clouds__a16-11),((clouds__a5-clouds__a3)+clouds__a17),
      (((-clouds__a5)-clouds__a3)+clouds__a17))),select((clouds__a16-14),select((clouds__a16-13),
      ((clouds__a5+clouds__a3)-clouds__a17),((clouds__a3-clouds__a5)-clouds__a17)),select((clouds__a16-15),
      ((clouds__a5-clouds__a3)-clouds__a17),(((-clouds__a5)-clouds__a3)-clouds__a17))))),select((clouds__a16-24),
      select((clouds__a16-20),select((clouds__a16-18),select((clouds__a16-17),((clouds__a5+clouds__a2)+clouds__a17),
      ((clouds__a2-clouds__a5)+clouds__a17)),select((clouds__a16-19),((clouds__a5-clouds__a2)+clouds__a17),
      (((-clouds__a5)-clouds__a2)+clouds__a17))),select((clouds__a16-22),select((clouds__a16-21),
      ((clouds__a5+clouds__a2)-clouds__a17),((clouds__a2-clouds__a5)-clouds__a17)),select((clouds__a16-23),
      ((clouds__a5-clouds__a2)-clouds__a17),(((-clouds__a5)-clouds__a2)-clouds__a17)))),select((clouds__a16-28),
      select((clouds__a16-26),select((clouds__a16-25),((clouds__a5+clouds__a2)+clouds__a3),
      ((clouds__a2-clouds__a5)+clouds__a3)),select((clouds__a16-27),((clouds__a5-clouds__a2)+clouds__a3),
      (((-clouds__a5)-clouds__a2)+clouds__a3))),select((clouds__a16-30),select((clouds__a16-29),
      ((clouds__a5+clouds__a2)-clouds__a3),((clouds__a2-clouds__a5)-clouds__a3)),select((clouds__a16-31),
      ((clouds__a5-clouds__a2)-clouds__a3),(((-clouds__a5)-clouds__a2)-clouds__a3)))))),
  select((clouds__a18-16),select((clouds__a18-8),select((clouds__a18-4),select((clouds__a18-2),select((clouds__a18-1),
      ((clouds__a2+clouds__a3)+clouds__a17),((clouds__a3-clouds__a2)+clouds__a17)),select((clouds__a18-3),
      ((clouds__a2-clouds__a3)+clouds__a17),(((-clouds__a2)-clouds__a3)+clouds__a17))),select((clouds__a18-6),
      select((clouds__a18-5),((clouds__a2+clouds__a3)-clouds__a17),((clouds__a3-clouds__a2)-clouds__a17)),
      select((clouds__a18-7),((clouds__a2-clouds__a3)-clouds__a17),(((-clouds__a2)-clouds__a3)-clouds__a17)))),
      select((clouds__a18-12),select((clouds__a18-10),select((clouds__a18-9),((clouds__a7+clouds__a3)+clouds__a17),
      ((clouds__a3-clouds__a7)+clouds__a17)),select((clouds__a18-11),((clouds__a7-clouds__a3)+clouds__a17),
      (((-clouds__a7)-clouds__a3)+clouds__a17))),select((clouds__a18-14),select((clouds__a18-13),
      ((clouds__a7+clouds__a3)-clouds__a17),((clouds__a3-clouds__a7)-clouds__a17)),select((clouds__a18-15),
      ((clouds__a7-clouds__a3)-clouds__a17),(((-clouds__a7)-clouds__a3)-clouds__a17))))),select((clouds__a18-24),
      select((clouds__a18-20),select((clouds__a18-18),select((clouds__a18-17),((clouds__a7+clouds__a2)+clouds__a17),
      ((clouds__a2-clouds__a7)+clouds__a17)),select((clouds__a18-19),((clouds__a7-clouds__a2)+clouds__a17),
      (((-clouds__a7)-clouds__a2)+clouds__a17))),select((clouds__a18-22),select((clouds__a18-21),
      ((clouds__a7+clouds__a2)-clouds__a17),((clouds__a2-clouds__a7)-clouds__a17)),select((clouds__a18-23),
      ((clouds__a7-clouds__a2)-clouds__a17),(((-clouds__a7)-clouds__a2)-clouds__a17)))),select((clouds__a18-28),
      select((clouds__a18-26),select((clouds__a18-25),((clouds__a7+clouds__a2)+clouds__a3),
      ((clouds__a2-clouds__a7)+clouds__a3)),select((clouds__a18-27),((clouds__a7-clouds__a2)+clouds__a3),
      (((-clouds__a7)-clouds__a2)+clouds__a3))),select((clouds__a18-30),select((clouds__a18-29),
      ((clouds__a7+clouds__a2)-clouds__a3),((clouds__a2-clouds__a7)-clouds__a3)),select((clouds__a18-31),
      ((clouds__a7-clouds__a2)-clouds__a3),(((-clouds__a7)-clouds__a2)-clouds__a3)))))),
  select((clouds__a19-16),select((clouds__a19-8),select((clouds__a19-4),select((clouds__a19-2),select((clouds__a19-1),
      ((clouds__a9+clouds__a3)+clouds__a17),((clouds__a3-clouds__a9)+clouds__a17)),select((clouds__a19-3),
      ((clouds__a9-clouds__a3)+clouds__a17),(((-clouds__a9)-clouds__a3)+clouds__a17))),select((clouds__a19-6),
      select((clouds__a19-5),((clouds__a9+clouds__a3)-clouds__a17),((clouds__a3-clouds__a9)-clouds__a17)),
      select((clouds__a19-7),((clouds__a9-clouds__a3)-clouds__a17),(((-clouds__a9)-clouds__a3)-clouds__a17)))),
      select((clouds__a19-12),select((clouds__a19-10),select((clouds__a19-9),((clouds__a5+clouds__a3)+clouds__a17),
      ((clouds__a3-clouds__a5)+clouds__a17)),select((clouds__a19-11),((clouds__a5-clouds__a3)+clouds__a17),
      (((-clouds__a5)-clouds__a3)+clouds__a17))),select((clouds__a19-14),select((clouds__a19-13),
      ((clouds__a5+clouds__a3)-clouds__a17),((clouds__a3-clouds__a5)-clouds__a17)),select((clouds__a19-15),
      ((clouds__a5-clouds__a3)-clouds__a17),(((-clouds__a5)-clouds__a3)-clouds__a17))))),select((clouds__a19-24),
      select((clouds__a19-20),select((clouds__a19-18),select((clouds__a19-17),((clouds__a5+clouds__a9)+clouds__a17),
      ((clouds__a9-clouds__a5)+clouds__a17)),select((clouds__a19-19),((clouds__a5-clouds__a9)+clouds__a17),
      (((-clouds__a5)-clouds__a9)+clouds__a17))),select((clouds__a19-22),select((clouds__a19-21),
      ((clouds__a5+clouds__a9)-clouds__a17),((clouds__a9-clouds__a5)-clouds__a17)),select((clouds__a19-23),
      ((clouds__a5-clouds__a9)-clouds__a17),(((-clouds__a5)-clouds__a9)-clouds__a17)))),select((clouds__a19-28),
      select((clouds__a19-26),select((clouds__a19-25),((clouds__a5+clouds__a9)+clouds__a3),
      ((clouds__a9-clouds__a5)+clouds__a3)),select((clouds__a19-27),((clouds__a5-clouds__a9)+clouds__a3),
      (((-clouds__a5)-clouds__a9)+clouds__a3))),select((clouds__a19-30),select((clouds__a19-29),
      ((clouds__a5+clouds__a9)-clouds__a3),((clouds__a9-clouds__a5)-clouds__a3)),select((clouds__a19-31),
      ((clouds__a5-clouds__a9)-clouds__a3),(((-clouds__a5)-clouds__a9)-clouds__a3)))))),
  select((clouds__a20-16),select((clouds__a20-8),select((clouds__a20-4),select((clouds__a20-2),select((clouds__a20-1),
      ((clouds__a9+clouds__a3)+clouds__a17),((clouds__a3-clouds__a9)+clouds__a17)),select((clouds__a20-3),
      ((clouds__a9-clouds__a3)+clouds__a17),(((-clouds__a9)-clouds__a3)+clouds__a17))),select((clouds__a20-6),
      select((clouds__a20-5),((clouds__a9+clouds__a3)-clouds__a17),((clouds__a3-clouds__a9)-clouds__a17)),
      select((clouds__a20-7),((clouds__a9-clouds__a3)-clouds__a17),(((-clouds__a9)-clouds__a3)-clouds__a17)))),
      select((clouds__a20-12),select((clouds__a20-10),select((clouds__a20-9),((clouds__a7+clouds__a3)+clouds__a17),
      ((clouds__a3-clouds__a7)+clouds__a17)),select((clouds__a20-11),((clouds__a7-clouds__a3)+clouds__a17),
      (((-clouds__a7)-clouds__a3)+clouds__a17))),select((clouds__a20-14),select((clouds__a20-13),
      ((clouds__a7+clouds__a3)-clouds__a17),((clouds__a3-clouds__a7)-clouds__a17)),select((clouds__a20-15),
      ((clouds__a7-clouds__a3)-clouds__a17),(((-clouds__a7)-clouds__a3)-clouds__a17))))),select((clouds__a20-24),
      select((clouds__a20-20),select((clouds__a20-18),select((clouds__a20-17),((clouds__a7+clouds__a9)+clouds__a17),
      ((clouds__a9-clouds__a7)+clouds__a17)),select((clouds__a20-19),((clouds__a7-clouds__a9)+clouds__a17),
      (((-clouds__a7)-clouds__a9)+clouds__a17))),select((clouds__a20-22),select((clouds__a20-21),
      ((clouds__a7+clouds__a9)-clouds__a17),((clouds__a9-clouds__a7)-clouds__a17)),select((clouds__a20-23),
      ((clouds__a7-clouds__a9)-clouds__a17),(((-clouds__a7)-clouds__a9)-clouds__a17)))),select((clouds__a20-28),
      select((clouds__a20-26),select((clouds__a20-25),((clouds__a7+clouds__a9)+clouds__a3),
      ((clouds__a9-clouds__a7)+clouds__a3)),select((clouds__a20-27),((clouds__a7-clouds__a9)+clouds__a3),
      (((-clouds__a7)-clouds__a9)+clouds__a3))),select((clouds__a20-30),select((clouds__a20-29),
      ((clouds__a7+clouds__a9)-clouds__a3),((clouds__a9-clouds__a7)-clouds__a3)),select((clouds__a20-31),
      ((clouds__a7-clouds__a9)-clouds__a3),(((-clouds__a7)-clouds__a9)-clouds__a3)))))),
  select((clouds__a21-16),select((clouds__a21-8),select((clouds__a21-4),select((clouds__a21-2),select((clouds__a21-1),
      ((clouds__a2+clouds__a12)+clouds__a17),((clouds__a12-clouds__a2)+clouds__a17)),select((clouds__a21-3),
      ((clouds__a2-clouds__a12)+clouds__a17),(((-clouds__a2)-clouds__a12)+clouds__a17))),select((clouds__a21-6),
      select((clouds__a21-5),((clouds__a2+clouds__a12)-clouds__a17),((clouds__a12-clouds__a2)-clouds__a17)),
      select((clouds__a21-7),((clouds__a2-clouds__a12)-clouds__a17),(((-clouds__a2)-clouds__a12)-clouds__a17)))),
      select((clouds__a21-12),select((clouds__a21-10),select((clouds__a21-9),((clouds__a5+clouds__a12)+clouds__a17),
      ((clouds__a12-clouds__a5)+clouds__a17)),select((clouds__a21-11),((clouds__a5-clouds__a12)+clouds__a17),
      (((-clouds__a5)-clouds__a12)+clouds__a17))),select((clouds__a21-14),select((clouds__a21-13),
      ((clouds__a5+clouds__a12)-clouds__a17),((clouds__a12-clouds__a5)-clouds__a17)),select((clouds__a21-15),
      ((clouds__a5-clouds__a12)-clouds__a17),(((-clouds__a5)-clouds__a12)-clouds__a17))))),select((clouds__a21-24),
      select((clouds__a21-20),select((clouds__a21-18),select((clouds__a21-17),((clouds__a5+clouds__a2)+clouds__a17),
      ((clouds__a2-clouds__a5)+clouds__a17)),select((clouds__a21-19),((clouds__a5-clouds__a2)+clouds__a17),
      (((-clouds__a5)-clouds__a2)+clouds__a17))),select((clouds__a21-22),select((clouds__a21-21),
      ((clouds__a5+clouds__a2)-clouds__a17),((clouds__a2-clouds__a5)-clouds__a17)),select((clouds__a21-23),
      ((clouds__a5-clouds__a2)-clouds__a17),(((-clouds__a5)-clouds__a2)-clouds__a17)))),select((clouds__a21-28),
      select((clouds__a21-26),select((clouds__a21-25),((clouds__a5+clouds__a2)+clouds__a12),
      ((clouds__a2-clouds__a5)+clouds__a12)),select((clouds__a21-27),((clouds__a5-clouds__a2)+clouds__a12),
      (((-clouds__a5)-clouds__a2)+clouds__a12))),select((clouds__a21-30),select((clouds__a21-29),
      ((clouds__a5+clouds__a2)-clouds__a12),((clouds__a2-clouds__a5)-clouds__a12)),select((clouds__a21-31),
      ((clouds__a5-clouds__a2)-clouds__a12),(((-clouds__a5)-clouds__a2)-clouds__a12)))))),
  select((clouds__a22-16),select((clouds__a22-8),select((clouds__a22-4),select((clouds__a22-2),select((clouds__a22-1),
      ((clouds__a2+clouds__a12)+clouds__a17),((clouds__a12-clouds__a2)+clouds__a17)),select((clouds__a22-3),
      ((clouds__a2-clouds__a12)+clouds__a17),(((-clouds__a2)-clouds__a12)+clouds__a17))),select((clouds__a22-6),
      select((clouds__a22-5),((clouds__a2+clouds__a12)-clouds__a17),((clouds__a12-clouds__a2)-clouds__a17)),
      select((clouds__a22-7),((clouds__a2-clouds__a12)-clouds__a17),(((-clouds__a2)-clouds__a12)-clouds__a17)))),
      select((clouds__a22-12),select((clouds__a22-10),select((clouds__a22-9),((clouds__a7+clouds__a12)+clouds__a17),
      ((clouds__a12-clouds__a7)+clouds__a17)),select((clouds__a22-11),((clouds__a7-clouds__a12)+clouds__a17),
      (((-clouds__a7)-clouds__a12)+clouds__a17))),select((clouds__a22-14),select((clouds__a22-13),
      ((clouds__a7+clouds__a12)-clouds__a17),((clouds__a12-clouds__a7)-clouds__a17)),select((clouds__a22-15),
      ((clouds__a7-clouds__a12)-clouds__a17),(((-clouds__a7)-clouds__a12)-clouds__a17))))),select((clouds__a22-24),
      select((clouds__a22-20),select((clouds__a22-18),select((clouds__a22-17),((clouds__a7+clouds__a2)+clouds__a17),
      ((clouds__a2-clouds__a7)+clouds__a17)),select((clouds__a22-19),((clouds__a7-clouds__a2)+clouds__a17),
      (((-clouds__a7)-clouds__a2)+clouds__a17))),select((clouds__a22-22),select((clouds__a22-21),
      ((clouds__a7+clouds__a2)-clouds__a17),((clouds__a2-clouds__a7)-clouds__a17)),select((clouds__a22-23),
      ((clouds__a7-clouds__a2)-clouds__a17),(((-clouds__a7)-clouds__a2)-clouds__a17)))),select((clouds__a22-28),
      select((clouds__a22-26),select((clouds__a22-25),((clouds__a7+clouds__a2)+clouds__a12),
      ((clouds__a2-clouds__a7)+clouds__a12)),select((clouds__a22-27),((clouds__a7-clouds__a2)+clouds__a12),
      (((-clouds__a7)-clouds__a2)+clouds__a12))),select((clouds__a22-30),select((clouds__a22-29),
      ((clouds__a7+clouds__a2)-clouds__a12),((clouds__a2-clouds__a7)-clouds__a12)),select((clouds__a22-31),
      ((clouds__a7-clouds__a2)-clouds__a12),(((-clouds__a7)-clouds__a2)-clouds__a12)))))),
  select((clouds__a23-16),select((clouds__a23-8),select((clouds__a23-4),select((clouds__a23-2),select((clouds__a23-1),
      ((clouds__a9+clouds__a12)+clouds__a17),((clouds__a12-clouds__a9)+clouds__a17)),select((clouds__a23-3),
      ((clouds__a9-clouds__a12)+clouds__a17),(((-clouds__a9)-clouds__a12)+clouds__a17))),select((clouds__a23-6),
      select((clouds__a23-5),((clouds__a9+clouds__a12)-clouds__a17),((clouds__a12-clouds__a9)-clouds__a17)),
      select((clouds__a23-7),((clouds__a9-clouds__a12)-clouds__a17),(((-clouds__a9)-clouds__a12)-clouds__a17)))),
      select((clouds__a23-12),select((clouds__a23-10),select((clouds__a23-9),((clouds__a5+clouds__a12)+clouds__a17),
      ((clouds__a12-clouds__a5)+clouds__a17)),select((clouds__a23-11),((clouds__a5-clouds__a12)+clouds__a17),
      (((-clouds__a5)-clouds__a12)+clouds__a17))),select((clouds__a23-14),select((clouds__a23-13),
      ((clouds__a5+clouds__a12)-clouds__a17),((clouds__a12-clouds__a5)-clouds__a17)),select((clouds__a23-15),
      ((clouds__a5-clouds__a12)-clouds__a17),(((-clouds__a5)-clouds__a12)-clouds__a17))))),select((clouds__a23-24),
      select((clouds__a23-20),select((clouds__a23-18),select((clouds__a23-17),((clouds__a5+clouds__a9)+clouds__a17),
      ((clouds__a9-clouds__a5)+clouds__a17)),select((clouds__a23-19),((clouds__a5-clouds__a9)+clouds__a17),
      (((-clouds__a5)-clouds__a9)+clouds__a17))),select((clouds__a23-22),select((clouds__a23-21),
      ((clouds__a5+clouds__a9)-clouds__a17),((clouds__a9-clouds__a5)-clouds__a17)),select((clouds__a23-23),
      ((clouds__a5-clouds__a9)-clouds__a17),(((-clouds__a5)-clouds__a9)-clouds__a17)))),select((clouds__a23-28),
      select((clouds__a23-26),select((clouds__a23-25),((clouds__a5+clouds__a9)+clouds__a12),
      ((clouds__a9-clouds__a5)+clouds__a12)),select((clouds__a23-27),((clouds__a5-clouds__a9)+clouds__a12),
      (((-clouds__a5)-clouds__a9)+clouds__a12))),select((clouds__a23-30),select((clouds__a23-29),
      ((clouds__a5+clouds__a9)-clouds__a12),((clouds__a9-clouds__a5)-clouds__a12)),select((clouds__a23-31),
      ((clouds__a5-clouds__a9)-clouds__a12),(((-clouds__a5)-clouds__a9)-clouds__a12)))))),
  select((clouds__a24-16),select((clouds__a24-8),select((clouds__a24-4),select((clouds__a24-2),select((clouds__a24-1),
      ((clouds__a9+clouds__a12)+clouds__a17),((clouds__a12-clouds__a9)+clouds__a17)),select((clouds__a24-3),
      ((clouds__a9-clouds__a12)+clouds__a17),(((-clouds__a9)-clouds__a12)+clouds__a17))),select((clouds__a24-6),
      select((clouds__a24-5),((clouds__a9+clouds__a12)-clouds__a17),((clouds__a12-clouds__a9)-clouds__a17)),
      select((clouds__a24-7),((clouds__a9-clouds__a12)-clouds__a17),(((-clouds__a9)-clouds__a12)-clouds__a17)))),
      select((clouds__a24-12),select((clouds__a24-10),select((clouds__a24-9),((clouds__a7+clouds__a12)+clouds__a17),
      ((clouds__a12-clouds__a7)+clouds__a17)),select((clouds__a24-11),((clouds__a7-clouds__a12)+clouds__a17),
      (((-clouds__a7)-clouds__a12)+clouds__a17))),select((clouds__a24-14),select((clouds__a24-13),
      ((clouds__a7+clouds__a12)-clouds__a17),((clouds__a12-clouds__a7)-clouds__a17)),select((clouds__a24-15),
      ((clouds__a7-clouds__a12)-clouds__a17),(((-clouds__a7)-clouds__a12)-clouds__a17))))),select((clouds__a24-24),
      select((clouds__a24-20),select((clouds__a24-18),select((clouds__a24-17),((clouds__a7+clouds__a9)+clouds__a17),
      ((clouds__a9-clouds__a7)+clouds__a17)),select((clouds__a24-19),((clouds__a7-clouds__a9)+clouds__a17),
      (((-clouds__a7)-clouds__a9)+clouds__a17))),select((clouds__a24-22),select((clouds__a24-21),
      ((clouds__a7+clouds__a9)-clouds__a17),((clouds__a9-clouds__a7)-clouds__a17)),select((clouds__a24-23),
      ((clouds__a7-clouds__a9)-clouds__a17),(((-clouds__a7)-clouds__a9)-clouds__a17)))),select((clouds__a24-28),
      select((clouds__a24-26),select((clouds__a24-25),((clouds__a7+clouds__a9)+clouds__a12),
      ((clouds__a9-clouds__a7)+clouds__a12)),select((clouds__a24-27),((clouds__a7-clouds__a9)+clouds__a12),
      (((-clouds__a7)-clouds__a9)+clouds__a12))),select((clouds__a24-30),select((clouds__a24-29),
      ((clouds__a7+clouds__a9)-clouds__a12),((clouds__a9-clouds__a7)-clouds__a12)),select((clouds__a24-31),
      ((clouds__a7-clouds__a9)-clouds__a12),(((-clouds__a7)-clouds__a9)-clouds__a12)))))))
}
#declare clouds__c68 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9, clouds__a10, clouds__a11, clouds__a12, clouds__a13, clouds__a14) {
  clouds__c69(mod(mod(((((clouds__a1+clouds__a2)*34)+10)*(clouds__a1+clouds__a2)),289),32),
  clouds__a3,
  clouds__a4,
  clouds__a5,
  clouds__a6,
  mod(mod(((((clouds__a7+clouds__a2)*34)+10)*(clouds__a7+clouds__a2)),289),32),
  (clouds__a6-1),
  mod(mod(((((clouds__a8+clouds__a2)*34)+10)*(clouds__a8+clouds__a2)),289),32),
  (clouds__a3-1),
  mod(mod(((((clouds__a9+clouds__a2)*34)+10)*(clouds__a9+clouds__a2)),289),32),
  mod(mod(((((clouds__a10+clouds__a2)*34)+10)*(clouds__a10+clouds__a2)),289),32),
  (clouds__a4-1),
  mod(mod(((((clouds__a11+clouds__a2)*34)+10)*(clouds__a11+clouds__a2)),289),32),
  mod(mod(((((clouds__a12+clouds__a2)*34)+10)*(clouds__a12+clouds__a2)),289),32),
  mod(mod(((((clouds__a13+clouds__a2)*34)+10)*(clouds__a13+clouds__a2)),289),32),
  mod(mod(((((clouds__a1+clouds__a14)*34)+10)*(clouds__a1+clouds__a14)),289),32),
  (clouds__a5-1),
  mod(mod(((((clouds__a7+clouds__a14)*34)+10)*(clouds__a7+clouds__a14)),289),32),
  mod(mod(((((clouds__a8+clouds__a14)*34)+10)*(clouds__a8+clouds__a14)),289),32),
  mod(mod(((((clouds__a9+clouds__a14)*34)+10)*(clouds__a9+clouds__a14)),289),32),
  mod(mod(((((clouds__a10+clouds__a14)*34)+10)*(clouds__a10+clouds__a14)),289),32),
  mod(mod(((((clouds__a11+clouds__a14)*34)+10)*(clouds__a11+clouds__a14)),289),32),
  mod(mod(((((clouds__a12+clouds__a14)*34)+10)*(clouds__a12+clouds__a14)),289),32),
  mod(mod(((((clouds__a13+clouds__a14)*34)+10)*(clouds__a13+clouds__a14)),289),32))
}
#declare clouds__c67 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9, clouds__a10) {
  clouds__c68(mod((((clouds__a1*34)+10)*clouds__a1),289),
  clouds__a3,
  clouds__a4,
  clouds__a5,
  clouds__a6,
  clouds__a7,
  mod((((clouds__a8*34)+10)*clouds__a8),289),
  mod((((clouds__a9*34)+10)*clouds__a9),289),
  mod((((clouds__a10*34)+10)*clouds__a10),289),
  mod((((clouds__a1*34)+44)*(clouds__a1+1)),289),
  mod((((clouds__a8*34)+44)*(clouds__a8+1)),289),
  mod((((clouds__a9*34)+44)*(clouds__a9+1)),289),
  mod((((clouds__a10*34)+44)*(clouds__a10+1)),289),
  select(((clouds__a3+1)-(clouds__a2-0.5)),(clouds__a3+1),0))
}
#declare clouds__c66 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9) {
  clouds__c67((mod((((clouds__a1*34)+10)*clouds__a1),289)+clouds__a2),
  clouds__a3,
  clouds__a4,
  clouds__a5,
  clouds__a6,
  clouds__a7,
  clouds__a8,
  (mod((((clouds__a9*34)+10)*clouds__a9),289)+clouds__a2),
  (mod((((clouds__a1*34)+44)*(clouds__a1+1)),289)+clouds__a2),
  (mod((((clouds__a9*34)+44)*(clouds__a9+1)),289)+clouds__a2))
}
#declare clouds__c65 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7,
    clouds__a8, clouds__a9) {
  clouds__c66((mod((((clouds__a1*34)+10)*clouds__a1),289)+clouds__a2),
  clouds__a3,
  clouds__a4,
  clouds__a5,
  clouds__a6,
  clouds__a7,
  clouds__a8,
  clouds__a9,
  (mod((((clouds__a1*34)+44)*(clouds__a1+1)),289)+clouds__a2))
}
#declare clouds__sn0 = function(clouds__a1, clouds__a2, clouds__a3, clouds__a4, clouds__a5, clouds__a6, clouds__a7) {
  clouds__c65(mod((floor(clouds__a1)+clouds__a5),289),
  mod((floor(clouds__a2)+clouds__a5),289),
  mod((floor(clouds__a3)+clouds__a5),289),
  clouds__a6,
  mod((mod((floor(clouds__a4)+clouds__a7),clouds__a6)+clouds__a6),clouds__a6),
  (clouds__a2-floor(clouds__a2)),
  (clouds__a3-floor(clouds__a3)),
  (clouds__a4-floor(clouds__a4)),
  (clouds__a1-floor(clouds__a1)))
}
// the texture at time clouds__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro clouds__at(clouds__t, clouds__k)
// texture value
#local clouds__c75 = function(clouds__a1) {
  select((clouds__a1-0.45),0,select((clouds__a1-0.95),((((clouds__a1-0.45)/max(0.49999999999999994,
      0.49999999999999994))*((clouds__a1-0.45)/max(0.49999999999999994,
      0.49999999999999994)))*(3-(((clouds__a1-0.45)/max(0.49999999999999994,0.49999999999999994))*2))),1))
}
#local clouds__c74 = function(clouds__a1, clouds__a2, clouds__a3) {
  clouds__c75(((((((((clouds__sn0(clouds__a1,clouds__a2,clouds__a3,0.75,0,3,0)+(clouds__sn0((clouds__a1*2),
      (clouds__a2*2),(clouds__a3*2),1.5,1,3,1)*0.5))+(clouds__sn0((clouds__a1*4),(clouds__a2*4),(clouds__a3*4),3,2,3,
      2)*0.25))+(clouds__sn0((clouds__a1*8),(clouds__a2*8),(clouds__a3*8),6,3,3,0)*0.125))+(clouds__sn0((clouds__a1*16),
      (clouds__a2*16),(clouds__a3*16),12,4,3,1)*0.0625))+(clouds__sn0((clouds__a1*32),(clouds__a2*32),(clouds__a3*32),
      24,5,3,2)*0.03125))+(clouds__sn0((clouds__a1*64),(clouds__a2*64),(clouds__a3*64),48,6,3,0)*0.015625))*0.8)+0.5))
}
#local clouds__value = function(x, y, z) {
  clouds__c74(((x*2)+0.3),
  ((y*2)+0.1),
  ((z*2)+0.37))
}
// colour channel
#local clouds__c78 = function(clouds__a1, clouds__a2) {
  select((clouds__a2-1),(((clouds__a1-clouds__a2)*0.3)+0.2),select((clouds__a2-2),
      (((clouds__a1-clouds__a2)*0.44999999999999996)+0.5),(((clouds__a1-clouds__a2)*0.050000000000000044)+0.95)))
}
#local clouds__c77 = function(clouds__a1) {
  clouds__c78(clouds__a1,
  min(floor(clouds__a1),2))
}
#local clouds__c76 = function(clouds__a1) {
  clouds__c77((min(max(clouds__a1,0),1)*3))
}
#local clouds__r = function(x, y, z) {
  clouds__c76(clouds__value(x,y,z))
}
// colour channel
#local clouds__c81 = function(clouds__a1, clouds__a2) {
  select((clouds__a2-1),(((clouds__a1-clouds__a2)*0.25)+0.4),select((clouds__a2-2),
      (((clouds__a1-clouds__a2)*0.29999999999999993)+0.65),(((clouds__a1-clouds__a2)*0.050000000000000044)+0.95)))
}
#local clouds__c80 = function(clouds__a1) {
  clouds__c81(clouds__a1,
  min(floor(clouds__a1),2))
}
#local clouds__c79 = function(clouds__a1) {
  clouds__c80((min(max(clouds__a1,0),1)*3))
}
#local clouds__g = function(x, y, z) {
  clouds__c79(clouds__value(x,y,z))
}
// colour channel
#local clouds__c84 = function(clouds__a1, clouds__a2) {
  select((clouds__a2-1),(((clouds__a1-clouds__a2)*0.050000000000000044)+0.85),select((clouds__a2-2),
      (((clouds__a1-clouds__a2)*0.06999999999999995)+0.9),(((clouds__a1-clouds__a2)*0.030000000000000027)+0.97)))
}
#local clouds__c83 = function(clouds__a1) {
  clouds__c84(clouds__a1,
  min(floor(clouds__a1),2))
}
#local clouds__c82 = function(clouds__a1) {
  clouds__c83((min(max(clouds__a1,0),1)*3))
}
#local clouds__b = function(x, y, z) {
  clouds__c82(clouds__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (clouds__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, clouds__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, clouds__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, clouds__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, clouds__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, clouds__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, clouds__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, clouds__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, clouds__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, clouds__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, clouds__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, clouds__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (clouds__fn) #undef clouds__fn #end
  #declare clouds__fn = function(x, y, z) { clouds__value(x, y, z) }
#break
#case (5)
  #ifdef (clouds__fn) #undef clouds__fn #end
  #declare clouds__fn = function(x, y, z) { clouds__r(x, y, z) }
#break
#case (6)
  #ifdef (clouds__fn) #undef clouds__fn #end
  #declare clouds__fn = function(x, y, z) { clouds__g(x, y, z) }
#break
#case (7)
  #ifdef (clouds__fn) #undef clouds__fn #end
  #declare clouds__fn = function(x, y, z) { clouds__b(x, y, z) }
#break
#case (8)
  #declare clouds_value = function(x, y, z) { clouds__value(x, y, z) }
  #declare clouds_r = function(x, y, z) { clouds__r(x, y, z) }
  #declare clouds_g = function(x, y, z) { clouds__g(x, y, z) }
  #declare clouds_b = function(x, y, z) { clouds__b(x, y, z) }
#break
#end
#end
#macro clouds_pigment(clouds__t) clouds__at(clouds__t, 0) #end
#macro clouds_normal(clouds__t) clouds__at(clouds__t, 1) #end
#macro clouds_transmit(clouds__t) clouds__at(clouds__t, 2) #end
#macro clouds_density(clouds__t) clouds__at(clouds__t, 3) #end
#macro clouds_function(clouds__t, clouds__c)
  #if (clouds__c < 0 | clouds__c > 3 | clouds__c != int(clouds__c))
    #error "clouds_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  clouds__at(clouds__t, 4 + clouds__c)
  function(x, y, z) { clouds__fn(x, y, z) }
#end
// the functions at the time the file is included
clouds__at(0, 8)
#end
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
    pigment { clouds_pigment(0) }
    finish { ambient 1 diffuse 0 }
  }
}
