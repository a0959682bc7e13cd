// texanim scene for POV-Ray 3.7: an orthographic view of the plane at 64 x 64 pixels.
// Render with +W64 +H64 Antialias=Off File_Gamma=1.0 (linear output),
// e.g. +FN16 for 16-bit PNG.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
// texanim: a texture for POV-Ray 3.7 (exact noise)
// time folded: the frame at t = 0.3333333333333333 whatever T is
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with lava__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   lava_pigment(T): macro, the colour as a pigment:
//       pigment { lava_pigment(0.5) }
//   lava_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { lava_transmit(0.5) }
//   lava_normal(T): macro, the value as bumps:
//       normal { lava_normal(0.5) 0.5 }
//   lava_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { lava_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   lava_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = lava_function(0.5, 0);
//   lava_value(x, y, z), lava_r(x, y, z),
//   lava_g(x, y, z), lava_b(x, y, z): those functions at the time when the
//       file is included: any (the texture does not change)
//   lava__inc: declared by the file, which may be included more than once
// (Earlier includes declared lava_pigment and lava_normal as objects at the
// ntime when the file was included; write lava_pigment(ntime) for those now.)
// Media: density { lava_pigment(T) } fails (a density is not a pigment); use
// lava_density(T) or the value under a colour map of one's own:
//   #declare F = lava_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (lava__inc)
#declare lava__inc = 1;
// signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the
// seed mod wp
#declare lava__c73 = function(lava__a1, lava__a2, lava__a3) {
  ((lava__a1+(lava__a2*(lava__a3-lava__a1)))*0.64)
}
#declare lava__c72 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6) {
  lava__c73((lava__a2+(lava__a3*(lava__a4-lava__a2))),
  (((lava__a1*lava__a1)*lava__a1)*((lava__a1*((lava__a1*6)-15))+10)),
  (lava__a5+(lava__a3*(lava__a6-lava__a5))))
}
#declare lava__c71 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8, lava__a9,
    lava__a10, lava__a11) {
  lava__c72(lava__a2,
  (lava__a3+(lava__a4*(lava__a5-lava__a3))),
  (((lava__a1*lava__a1)*lava__a1)*((lava__a1*((lava__a1*6)-15))+10)),
  (lava__a6+(lava__a4*(lava__a7-lava__a6))),
  (lava__a8+(lava__a4*(lava__a9-lava__a8))),
  (lava__a10+(lava__a4*(lava__a11-lava__a10))))
}
#declare lava__c70 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8, lava__a9,
    lava__a10, lava__a11, lava__a12, lava__a13, lava__a14, lava__a15, lava__a16, lava__a17, lava__a18, lava__a19,
    lava__a20) {
  lava__c71(lava__a2,
  lava__a3,
  (lava__a4+(lava__a5*(lava__a6-lava__a4))),
  (((lava__a1*lava__a1)*lava__a1)*((lava__a1*((lava__a1*6)-15))+10)),
  (lava__a7+(lava__a5*(lava__a8-lava__a7))),
  (lava__a9+(lava__a5*(lava__a10-lava__a9))),
  (lava__a11+(lava__a5*(lava__a12-lava__a11))),
  (lava__a13+(lava__a5*(lava__a14-lava__a13))),
  (lava__a15+(lava__a5*(lava__a16-lava__a15))),
  (lava__a17+(lava__a5*(lava__a18-lava__a17))),
  (lava__a19+(lava__a5*(lava__a20-lava__a19))))
}
#declare lava__c69 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8, lava__a9,
    lava__a10, lava__a11, lava__a12, lava__a13, lava__a14, lava__a15, lava__a16, lava__a17, lava__a18, lava__a19,
    lava__a20, lava__a21, lava__a22, lava__a23, lava__a24) {
  lava__c70(lava__a2,
  lava__a3,
  lava__a4,
  select((lava__a1-16),select((lava__a1-8),select((lava__a1-4),select((lava__a1-2),select((lava__a1-1),
      ((lava__a2+lava__a3)+lava__a4),((lava__a3-lava__a2)+lava__a4)),select((lava__a1-3),((lava__a2-lava__a3)+lava__a4),
      (((-lava__a2)-lava__a3)+lava__a4))),select((lava__a1-6),select((lava__a1-5),((lava__a2+lava__a3)-lava__a4),
      ((lava__a3-lava__a2)-lava__a4)),select((lava__a1-7),((lava__a2-lava__a3)-lava__a4),
      (((-lava__a2)-lava__a3)-lava__a4)))),select((lava__a1-12),select((lava__a1-10),select((lava__a1-9),
      ((lava__a5+lava__a3)+lava__a4),((lava__a3-lava__a5)+lava__a4)),select((lava__a1-11),
      ((lava__a5-lava__a3)+lava__a4),(((-lava__a5)-lava__a3)+lava__a4))),select((lava__a1-14),select((lava__a1-13),
      ((lava__a5+lava__a3)-lava__a4),((lava__a3-lava__a5)-lava__a4)),select((lava__a1-15),
      ((lava__a5-lava__a3)-lava__a4),(((-lava__a5)-lava__a3)-lava__a4))))),select((lava__a1-24),select((lava__a1-20),
      select((lava__a1-18),select((lava__a1-17),((lava__a5+lava__a2)+lava__a4),((lava__a2-lava__a5)+lava__a4)),
      select((lava__a1-19),((lava__a5-lava__a2)+lava__a4),(((-lava__a5)-lava__a2)+lava__a4))),select((lava__a1-22),
      select((lava__a1-21),((lava__a5+lava__a2)-lava__a4),((lava__a2-lava__a5)-lava__a4)),select((lava__a1-23),
      ((lava__a5-lava__a2)-lava__a4),(((-lava__a5)-lava__a2)-lava__a4)))),select((lava__a1-28),select((lava__a1-26),
      select((lava__a1-25),((lava__a5+lava__a2)+lava__a3),((lava__a2-lava__a5)+lava__a3)),select((lava__a1-27),
      ((lava__a5-lava__a2)+lava__a3),(((-lava__a5)-lava__a2)+lava__a3))),select((lava__a1-30),select((lava__a1-29),
      ((lava__a5+lava__a2)-lava__a3),((lava__a2-lava__a5)-lava__a3)),select((lava__a1-31),
      ((lava__a5-lava__a2)-lava__a3),(((-lava__a5)-lava__a2)-lava__a3)))))),
  (((lava__a5*lava__a5)*lava__a5)*((lava__a5*((lava__a5*6)-15))+10)),
  select((lava__a6-16),select((lava__a6-8),select((lava__a6-4),select((lava__a6-2),select((lava__a6-1),
      ((lava__a2+lava__a3)+lava__a4),((lava__a3-lava__a2)+lava__a4)),select((lava__a6-3),((lava__a2-lava__a3)+lava__a4),
      (((-lava__a2)-lava__a3)+lava__a4))),select((lava__a6-6),select((lava__a6-5),((lava__a2+lava__a3)-lava__a4),
      ((lava__a3-lava__a2)-lava__a4)),select((lava__a6-7),((lava__a2-lava__a3)-lava__a4),
      (((-lava__a2)-lava__a3)-lava__a4)))),select((lava__a6-12),select((lava__a6-10),select((lava__a6-9),
      ((lava__a7+lava__a3)+lava__a4),((lava__a3-lava__a7)+lava__a4)),select((lava__a6-11),
      ((lava__a7-lava__a3)+lava__a4),(((-lava__a7)-lava__a3)+lava__a4))),select((lava__a6-14),select((lava__a6-13),
      ((lava__a7+lava__a3)-lava__a4),((lava__a3-lava__a7)-lava__a4)),select((lava__a6-15),
      ((lava__a7-lava__a3)-lava__a4),(((-lava__a7)-lava__a3)-lava__a4))))),select((lava__a6-24),select((lava__a6-20),
      select((lava__a6-18),select((lava__a6-17),((lava__a7+lava__a2)+lava__a4),((lava__a2-lava__a7)+lava__a4)),
      select((lava__a6-19),((lava__a7-lava__a2)+lava__a4),(((-lava__a7)-lava__a2)+lava__a4))),select((lava__a6-22),
      select((lava__a6-21),((lava__a7+lava__a2)-lava__a4),((lava__a2-lava__a7)-lava__a4)),select((lava__a6-23),
      ((lava__a7-lava__a2)-lava__a4),(((-lava__a7)-lava__a2)-lava__a4)))),select((lava__a6-28),select((lava__a6-26),
      select((lava__a6-25),((lava__a7+lava__a2)+lava__a3),((lava__a2-lava__a7)+lava__a3)),select((lava__a6-27),
      ((lava__a7-lava__a2)+lava__a3),(((-lava__a7)-lava__a2)+lava__a3))),select((lava__a6-30),select((lava__a6-29),
      ((lava__a7+lava__a2)-lava__a3),((lava__a2-lava__a7)-lava__a3)),select((lava__a6-31),
      ((lava__a7-lava__a2)-lava__a3),(((-lava__a7)-lava__a2)-lava__a3)))))),
  select((lava__a8-16),select((lava__a8-8),select((lava__a8-4),select((lava__a8-2),select((lava__a8-1),
      ((lava__a9+lava__a3)+lava__a4),((lava__a3-lava__a9)+lava__a4)),select((lava__a8-3),((lava__a9-lava__a3)+lava__a4),
      (((-lava__a9)-lava__a3)+lava__a4))),select((lava__a8-6),select((lava__a8-5),((lava__a9+lava__a3)-lava__a4),
      ((lava__a3-lava__a9)-lava__a4)),select((lava__a8-7),((lava__a9-lava__a3)-lava__a4),
      (((-lava__a9)-lava__a3)-lava__a4)))),select((lava__a8-12),select((lava__a8-10),select((lava__a8-9),
      ((lava__a5+lava__a3)+lava__a4),((lava__a3-lava__a5)+lava__a4)),select((lava__a8-11),
      ((lava__a5-lava__a3)+lava__a4),(((-lava__a5)-lava__a3)+lava__a4))),select((lava__a8-14),select((lava__a8-13),
      ((lava__a5+lava__a3)-lava__a4),((lava__a3-lava__a5)-lava__a4)),select((lava__a8-15),
      ((lava__a5-lava__a3)-lava__a4),(((-lava__a5)-lava__a3)-lava__a4))))),select((lava__a8-24),select((lava__a8-20),
      select((lava__a8-18),select((lava__a8-17),((lava__a5+lava__a9)+lava__a4),((lava__a9-lava__a5)+lava__a4)),
      select((lava__a8-19),((lava__a5-lava__a9)+lava__a4),(((-lava__a5)-lava__a9)+lava__a4))),select((lava__a8-22),
      select((lava__a8-21),((lava__a5+lava__a9)-lava__a4),((lava__a9-lava__a5)-lava__a4)),select((lava__a8-23),
      ((lava__a5-lava__a9)-lava__a4),(((-lava__a5)-lava__a9)-lava__a4)))),select((lava__a8-28),select((lava__a8-26),
      select((lava__a8-25),((lava__a5+lava__a9)+lava__a3),((lava__a9-lava__a5)+lava__a3)),select((lava__a8-27),
      ((lava__a5-lava__a9)+lava__a3),(((-lava__a5)-lava__a9)+lava__a3))),select((lava__a8-30),select((lava__a8-29),
      ((lava__a5+lava__a9)-lava__a3),((lava__a9-lava__a5)-lava__a3)),select((lava__a8-31),
      ((lava__a5-lava__a9)-lava__a3),(((-lava__a5)-lava__a9)-lava__a3)))))),
  select((lava__a10-16),select((lava__a10-8),select((lava__a10-4),select((lava__a10-2),select((lava__a10-1),
      ((lava__a9+lava__a3)+lava__a4),((lava__a3-lava__a9)+lava__a4)),select((lava__a10-3),
      ((lava__a9-lava__a3)+lava__a4),(((-lava__a9)-lava__a3)+lava__a4))),select((lava__a10-6),select((lava__a10-5),
      ((lava__a9+lava__a3)-lava__a4),((lava__a3-lava__a9)-lava__a4)),select((lava__a10-7),
      ((lava__a9-lava__a3)-lava__a4),(((-lava__a9)-lava__a3)-lava__a4)))),select((lava__a10-12),select((lava__a10-10),
      select((lava__a10-9),((lava__a7+lava__a3)+lava__a4),((lava__a3-lava__a7)+lava__a4)),select((lava__a10-11),
      ((lava__a7-lava__a3)+lava__a4),(((-lava__a7)-lava__a3)+lava__a4))),select((lava__a10-14),select((lava__a10-13),
      ((lava__a7+lava__a3)-lava__a4),((lava__a3-lava__a7)-lava__a4)),select((lava__a10-15),
      ((lava__a7-lava__a3)-lava__a4),(((-lava__a7)-lava__a3)-lava__a4))))),select((lava__a10-24),select((lava__a10-20),
      select((lava__a10-18),select((lava__a10-17),((lava__a7+lava__a9)+lava__a4),((lava__a9-lava__a7)+lava__a4)),
      select((lava__a10-19),((lava__a7-lava__a9)+lava__a4),(((-lava__a7)-lava__a9)+lava__a4))),select((lava__a10-22),
      select((lava__a10-21),((lava__a7+lava__a9)-lava__a4),((lava__a9-lava__a7)-lava__a4)),select((lava__a10-23),
      ((lava__a7-lava__a9)-lava__a4),(((-lava__a7)-lava__a9)-lava__a4)))),select((lava__a10-28),select((lava__a10-26),
      select((lava__a10-25),((lava__a7+lava__a9)+lava__a3),((lava__a9-lava__a7)+lava__a3)),select((lava__a10-27),
      ((lava__a7-lava__a9)+lava__a3),(((-lava__a7)-lava__a9)+lava__a3))),select((lava__a10-30),select((lava__a10-29),
      ((lava__a7+lava__a9)-lava__a3),((lava__a9-lava__a7)-lava__a3)),select((lava__a10-31),
      ((lava__a7-lava__a9)-lava__a3),(((-lava__a7)-lava__a9)-lava__a3)))))),
  select((lava__a11-16),select((lava__a11-8),select((lava__a11-4),select((lava__a11-2),select((lava__a11-1),
      ((lava__a2+lava__a12)+lava__a4),((lava__a12-lava__a2)+lava__a4)),select((lava__a11-3),
      ((lava__a2-lava__a12)+lava__a4),(((-lava__a2)-lava__a12)+lava__a4))),select((lava__a11-6),select((lava__a11-5),
      ((lava__a2+lava__a12)-lava__a4),((lava__a12-lava__a2)-lava__a4)),select((lava__a11-7),
      ((lava__a2-lava__a12)-lava__a4),(((-lava__a2)-lava__a12)-lava__a4)))),select((lava__a11-12),select((lava__a11-10),
      select((lava__a11-9),((lava__a5+lava__a12)+lava__a4),((lava__a12-lava__a5)+lava__a4)),select((lava__a11-11),
      ((lava__a5-lava__a12)+lava__a4),(((-lava__a5)-lava__a12)+lava__a4))),select((lava__a11-14),select((lava__a11-13),
      ((lava__a5+lava__a12)-lava__a4),((lava__a12-lava__a5)-lava__a4)),select((lava__a11-15),
      ((lava__a5-lava__a12)-lava__a4),(((-lava__a5)-lava__a12)-lava__a4))))),select((lava__a11-24),
      select((lava__a11-20),select((lava__a11-18),select((lava__a11-17),((lava__a5+lava__a2)+lava__a4),
      ((lava__a2-lava__a5)+lava__a4)),select((lava__a11-19),((lava__a5-lava__a2)+lava__a4),
      (((-lava__a5)-lava__a2)+lava__a4))),select((lava__a11-22),select((lava__a11-21),((lava__a5+lava__a2)-lava__a4),
      ((lava__a2-lava__a5)-lava__a4)),select((lava__a11-23),((lava__a5-lava__a2)-lava__a4),
      (((-lava__a5)-lava__a2)-lava__a4)))),select((lava__a11-28),select((lava__a11-26),select((lava__a11-25),
      ((lava__a5+lava__a2)+lava__a12),((lava__a2-lava__a5)+lava__a12)),select((lava__a11-27),
      ((lava__a5-lava__a2)+lava__a12),(((-lava__a5)-lava__a2)+lava__a12))),select((lava__a11-30),select((lava__a11-29),
      ((lava__a5+lava__a2)-lava__a12),((lava__a2-lava__a5)-lava__a12)),select((lava__a11-31),
      ((lava__a5-lava__a2)-lava__a12),(((-lava__a5)-lava__a2)-lava__a12)))))),
  select((lava__a13-16),select((lava__a13-8),select((lava__a13-4),select((lava__a13-2),select((lava__a13-1),
      ((lava__a2+lava__a12)+lava__a4),((lava__a12-lava__a2)+lava__a4)),select((lava__a13-3),
      ((lava__a2-lava__a12)+lava__a4),(((-lava__a2)-lava__a12)+lava__a4))),select((lava__a13-6),select((lava__a13-5),
      ((lava__a2+lava__a12)-lava__a4),((lava__a12-lava__a2)-lava__a4)),select((lava__a13-7),
      ((lava__a2-lava__a12)-lava__a4),(((-lava__a2)-lava__a12)-lava__a4)))),select((lava__a13-12),select((lava__a13-10),
      select((lava__a13-9),((lava__a7+lava__a12)+lava__a4),((lava__a12-lava__a7)+lava__a4)),select((lava__a13-11),
      ((lava__a7-lava__a12)+lava__a4),(((-lava__a7)-lava__a12)+lava__a4))),select((lava__a13-14),select((lava__a13-13),
      ((lava__a7+lava__a12)-lava__a4),((lava__a12-lava__a7)-lava__a4)),select((lava__a13-15),
      ((lava__a7-lava__a12)-lava__a4),(((-lava__a7)-lava__a12)-lava__a4))))),select((lava__a13-24),
      select((lava__a13-20),select((lava__a13-18),select((lava__a13-17),((lava__a7+lava__a2)+lava__a4),
      ((lava__a2-lava__a7)+lava__a4)),select((lava__a13-19),((lava__a7-lava__a2)+lava__a4),
      (((-lava__a7)-lava__a2)+lava__a4))),select((lava__a13-22),select((lava__a13-21),((lava__a7+lava__a2)-lava__a4),
      ((lava__a2-lava__a7)-lava__a4)),select((lava__a13-23),((lava__a7-lava__a2)-lava__a4),
      (((-lava__a7)-lava__a2)-lava__a4)))),select((lava__a13-28),select((lava__a13-26),select((lava__a13-25),
      ((lava__a7+lava__a2)+lava__a12),((lava__a2-lava__a7)+lava__a12)),select((lava__a13-27),
      ((lava__a7-lava__a2)+lava__a12),(((-lava__a7)-lava__a2)+lava__a12))),select((lava__a13-30),select((lava__a13-29),
      ((lava__a7+lava__a2)-lava__a12),((lava__a2-lava__a7)-lava__a12)),select((lava__a13-31),
      ((lava__a7-lava__a2)-lava__a12),(((-lava__a7)-lava__a2)-lava__a12)))))),
  select((lava__a14-16),select((lava__a14-8),select((lava__a14-4),select((lava__a14-2),select((lava__a14-1),
      ((lava__a9+lava__a12)+lava__a4),((lava__a12-lava__a9)+lava__a4)),select((lava__a14-3),
      ((lava__a9-lava__a12)+lava__a4),(((-lava__a9)-lava__a12)+lava__a4))),select((lava__a14-6),select((lava__a14-5),
      ((lava__a9+lava__a12)-lava__a4),((lava__a12-lava__a9)-lava__a4)),select((lava__a14-7),
      ((lava__a9-lava__a12)-lava__a4),(((-lava__a9)-lava__a12)-lava__a4)))),select((lava__a14-12),select((lava__a14-10),
      select((lava__a14-9),((lava__a5+lava__a12)+lava__a4),((lava__a12-lava__a5)+lava__a4)),select((lava__a14-11),
      ((lava__a5-lava__a12)+lava__a4),(((-lava__a5)-lava__a12)+lava__a4))),select((lava__a14-14),select((lava__a14-13),
      ((lava__a5+lava__a12)-lava__a4),((lava__a12-lava__a5)-lava__a4)),select((lava__a14-15),
      ((lava__a5-lava__a12)-lava__a4),(((-lava__a5)-lava__a12)-lava__a4))))),select((lava__a14-24),
      select((lava__a14-20),select((lava__a14-18),select((lava__a14-17),((lava__a5+lava__a9)+lava__a4),
      ((lava__a9-lava__a5)+lava__a4)),select((lava__a14-19),((lava__a5-lava__a9)+lava__a4),
      (((-lava__a5)-lava__a9)+lava__a4))),select((lava__a14-22),select((lava__a14-21),((lava__a5+lava__a9)-lava__a4),
      ((lava__a9-lava__a5)-lava__a4)),select((lava__a14-23),((lava__a5-lava__a9)-lava__a4),
      (((-lava__a5)-lava__a9)-lava__a4)))),select((lava__a14-28),select((lava__a14-26),select((lava__a14-25),
      ((lava__a5+lava__a9)+lava__a12),((lava__a9-lava__a5)+lava__a12)),select((lava__a14-27),
      ((lava__a5-lava__a9)+lava__a12),(((-lava__a5)-lava__a9)+lava__a12))),select((lava__a14-30),select((lava__a14-29),
      ((lava__a5+lava__a9)-lava__a12),((lava__a9-lava__a5)-lava__a12)),select((lava__a14-31),
      ((lava__a5-lava__a9)-lava__a12),(((-lava__a5)-lava__a9)-lava__a12)))))),
  select((lava__a15-16),select((lava__a15-8),select((lava__a15-4),select((lava__a15-2),select((lava__a15-1),
      ((lava__a9+lava__a12)+lava__a4),((lava__a12-lava__a9)+lava__a4)),select((lava__a15-3),
      ((lava__a9-lava__a12)+lava__a4),(((-lava__a9)-lava__a12)+lava__a4))),select((lava__a15-6),select((lava__a15-5),
      ((lava__a9+lava__a12)-lava__a4),((lava__a12-lava__a9)-lava__a4)),select((lava__a15-7),
      ((lava__a9-lava__a12)-lava__a4),(((-lava__a9)-lava__a12)-lava__a4)))),select((lava__a15-12),select((lava__a15-10),
      select((lava__a15-9),((lava__a7+lava__a12)+lava__a4),((lava__a12-lava__a7)+lava__a4)),select((lava__a15-11),
      ((lava__a7-lava__a12)+lava__a4),(((-lava__a7)-lava__a12)+lava__a4))),select((lava__a15-14),select((lava__a15-13),
      ((lava__a7+lava__a12)-lava__a4),((lava__a12-lava__a7)-lava__a4)),select((lava__a15-15),
      ((lava__a7-lava__a12)-lava__a4),(((-lava__a7)-lava__a12)-lava__a4))))),select((lava__a15-24),
      select((lava__a15-20),select((lava__a15-18),select((lava__a15-17),((lava__a7+lava__a9)+lava__a4),
      ((lava__a9-lava__a7)+lava__a4)),select((lava__a15-19),((lava__a7-lava__a9)+lava__a4),
      (((-lava__a7)-lava__a9)+lava__a4))),select((lava__a15-22),select((lava__a15-21),((lava__a7+lava__a9)-lava__a4),
      ((lava__a9-lava__a7)-lava__a4)),select((lava__a15-23),((lava__a7-lava__a9)-lava__a4),
      (((-lava__a7)-lava__a9)-lava__a4)))),select((lava__a15-28),select((lava__a15-26),select((lava__a15-25),
      ((lava__a7+lava__a9)+lava__a12),((lava__a9-lava__a7)+lava__a12)),select((lava__a15-27),
      ((lava__a7-lava__a9)+lava__a12),(((-lava__a7)-lava__a9)+lava__a12))),select((lava__a15-30),select((lava__a15-29),
      ((lava__a7+lava__a9)-lava__a12),((lava__a9-lava__a7)-lava__a12)),select((lava__a15-31),
      ((lava__a7-lava__a9)-lava__a12),(((-lava__a7)-lava__a9)-lava__a12)))))),
  select((lava__a16-16),select((lava__a16-8),select((lava__a16-4),select((lava__a16-2),select((lava__a16-1),
      ((lava__a2+lava__a3)+lava__a17),((lava__a3-lava__a2)+lava__a17)),select((lava__a16-3),
      ((lava__a2-lava__a3)+lava__a17),(((-lava__a2)-lava__a3)+lava__a17))),select((lava__a16-6),select((lava__a16-5),
      ((lava__a2+lava__a3)-lava__a17),((lava__a3-lava__a2)-lava__a17)),select((lava__a16-7),
      ((lava__a2-lava__a3)-lava__a17),(((-lava__a2)-lava__a3)-lava__a17)))),select((lava__a16-12),select((lava__a16-10),
      select((lava__a16-9),((lava__a5+lava__a3)+lava__a17),((lava__a3-lava__a5)+lava__a17)),select((lava__a16-11),
      ((lava__a5-lava__a3)+lava__a17),(((-lava__a5)-lava__a3)+lava__a17))),select((lava__a16-14),select((lava__a16-13),
      ((lava__a5+lava__a3)-lava__a17),((lava__a3-lava__a5)-lava__a17)),select((lava__a16-15),
      ((lava__a5-lava__a3)-lava__a17),(((-lava__a5)-lava__a3)-lava__a17))))),select((lava__a16-24),
      select((lava__a16-20),select((lava__a16-18),select((lava__a16-17),((lava__a5+lava__a2)+lava__a17),
      ((lava__a2-lava__a5)+lava__a17)),select((lava__a16-19),((lava__a5-lava__a2)+lava__a17),
      (((-lava__a5)-lava__a2)+lava__a17))),select((lava__a16-22),select((lava__a16-21),((lava__a5+lava__a2)-lava__a17),
      ((lava__a2-lava__a5)-lava__a17)),select((lava__a16-23),((lava__a5-lava__a2)-lava__a17),
      (((-lava__a5)-lava__a2)-lava__a17)))),select((lava__a16-28),select((lava__a16-26),select((lava__a16-25),
      ((lava__a5+lava__a2)+lava__a3),((lava__a2-lava__a5)+lava__a3)),select((lava__a16-27),
      ((lava__a5-lava__a2)+lava__a3),(((-lava__a5)-lava__a2)+lava__a3))),select((lava__a16-30),select((lava__a16-29),
      ((lava__a5+lava__a2)-lava__a3),((lava__a2-lava__a5)-lava__a3)),select((lava__a16-31),
      ((lava__a5-lava__a2)-lava__a3),(((-lava__a5)-lava__a2)-lava__a3)))))),
  select((lava__a18-16),select((lava__a18-8),select((lava__a18-4),select((lava__a18-2),select((lava__a18-1),
      ((lava__a2+lava__a3)+lava__a17),((lava__a3-lava__a2)+lava__a17)),select((lava__a18-3),
      ((lava__a2-lava__a3)+lava__a17),(((-lava__a2)-lava__a3)+lava__a17))),select((lava__a18-6),select((lava__a18-5),
      ((lava__a2+lava__a3)-lava__a17),((lava__a3-lava__a2)-lava__a17)),select((lava__a18-7),
      ((lava__a2-lava__a3)-lava__a17),(((-lava__a2)-lava__a3)-lava__a17)))),select((lava__a18-12),select((lava__a18-10),
      select((lava__a18-9),((lava__a7+lava__a3)+lava__a17),((lava__a3-lava__a7)+lava__a17)),select((lava__a18-11),
      ((lava__a7-lava__a3)+lava__a17),(((-lava__a7)-lava__a3)+lava__a17))),select((lava__a18-14),select((lava__a18-13),
      ((lava__a7+lava__a3)-lava__a17),((lava__a3-lava__a7)-lava__a17)),select((lava__a18-15),
      ((lava__a7-lava__a3)-lava__a17),(((-lava__a7)-lava__a3)-lava__a17))))),select((lava__a18-24),
      select((lava__a18-20),select((lava__a18-18),select((lava__a18-17),((lava__a7+lava__a2)+lava__a17),
      ((lava__a2-lava__a7)+lava__a17)),select((lava__a18-19),((lava__a7-lava__a2)+lava__a17),
      (((-lava__a7)-lava__a2)+lava__a17))),select((lava__a18-22),select((lava__a18-21),((lava__a7+lava__a2)-lava__a17),
      ((lava__a2-lava__a7)-lava__a17)),select((lava__a18-23),((lava__a7-lava__a2)-lava__a17),
      (((-lava__a7)-lava__a2)-lava__a17)))),select((lava__a18-28),select((lava__a18-26),select((lava__a18-25),
      ((lava__a7+lava__a2)+lava__a3),((lava__a2-lava__a7)+lava__a3)),select((lava__a18-27),
      ((lava__a7-lava__a2)+lava__a3),(((-lava__a7)-lava__a2)+lava__a3))),select((lava__a18-30),select((lava__a18-29),
      ((lava__a7+lava__a2)-lava__a3),((lava__a2-lava__a7)-lava__a3)),select((lava__a18-31),
      ((lava__a7-lava__a2)-lava__a3),(((-lava__a7)-lava__a2)-lava__a3)))))),
  select((lava__a19-16),select((lava__a19-8),select((lava__a19-4),select((lava__a19-2),select((lava__a19-1),
      ((lava__a9+lava__a3)+lava__a17),((lava__a3-lava__a9)+lava__a17)),select((lava__a19-3),
      ((lava__a9-lava__a3)+lava__a17),(((-lava__a9)-lava__a3)+lava__a17))),select((lava__a19-6),select((lava__a19-5),
      ((lava__a9+lava__a3)-lava__a17),((lava__a3-lava__a9)-lava__a17)),select((lava__a19-7),
      ((lava__a9-lava__a3)-lava__a17),(((-lava__a9)-lava__a3)-lava__a17)))),select((lava__a19-12),select((lava__a19-10),
      select((lava__a19-9),((lava__a5+lava__a3)+lava__a17),((lava__a3-lava__a5)+lava__a17)),select((lava__a19-11),
      ((lava__a5-lava__a3)+lava__a17),(((-lava__a5)-lava__a3)+lava__a17))),select((lava__a19-14),select((lava__a19-13),
      ((lava__a5+lava__a3)-lava__a17),((lava__a3-lava__a5)-lava__a17)),select((lava__a19-15),
      ((lava__a5-lava__a3)-lava__a17),(((-lava__a5)-lava__a3)-lava__a17))))),select((lava__a19-24),
      select((lava__a19-20),select((lava__a19-18),select((lava__a19-17),((lava__a5+lava__a9)+lava__a17),
      ((lava__a9-lava__a5)+lava__a17)),select((lava__a19-19),((lava__a5-lava__a9)+lava__a17),
      (((-lava__a5)-lava__a9)+lava__a17))),select((lava__a19-22),select((lava__a19-21),((lava__a5+lava__a9)-lava__a17),
      ((lava__a9-lava__a5)-lava__a17)),select((lava__a19-23),((lava__a5-lava__a9)-lava__a17),
      (((-lava__a5)-lava__a9)-lava__a17)))),select((lava__a19-28),select((lava__a19-26),select((lava__a19-25),
      ((lava__a5+lava__a9)+lava__a3),((lava__a9-lava__a5)+lava__a3)),select((lava__a19-27),
      ((lava__a5-lava__a9)+lava__a3),(((-lava__a5)-lava__a9)+lava__a3))),select((lava__a19-30),select((lava__a19-29),
      ((lava__a5+lava__a9)-lava__a3),((lava__a9-lava__a5)-lava__a3)),select((lava__a19-31),
      ((lava__a5-lava__a9)-lava__a3),(((-lava__a5)-lava__a9)-lava__a3)))))),
  select((lava__a20-16),select((lava__a20-8),select((lava__a20-4),select((lava__a20-2),select((lava__a20-1),
      ((lava__a9+lava__a3)+lava__a17),((lava__a3-lava__a9)+lava__a17)),select((lava__a20-3),
      ((lava__a9-lava__a3)+lava__a17),(((-lava__a9)-lava__a3)+lava__a17))),select((lava__a20-6),select((lava__a20-5),
      ((lava__a9+lava__a3)-lava__a17),((lava__a3-lava__a9)-lava__a17)),select((lava__a20-7),
      ((lava__a9-lava__a3)-lava__a17),(((-lava__a9)-lava__a3)-lava__a17)))),select((lava__a20-12),select((lava__a20-10),
      select((lava__a20-9),((lava__a7+lava__a3)+lava__a17),((lava__a3-lava__a7)+lava__a17)),select((lava__a20-11),
      ((lava__a7-lava__a3)+lava__a17),(((-lava__a7)-lava__a3)+lava__a17))),select((lava__a20-14),select((lava__a20-13),
      ((lava__a7+lava__a3)-lava__a17),((lava__a3-lava__a7)-lava__a17)),select((lava__a20-15),
      ((lava__a7-lava__a3)-lava__a17),(((-lava__a7)-lava__a3)-lava__a17))))),select((lava__a20-24),
      select((lava__a20-20),select((lava__a20-18),select((lava__a20-17),((lava__a7+lava__a9)+lava__a17),
      ((lava__a9-lava__a7)+lava__a17)),select((lava__a20-19),((lava__a7-lava__a9)+lava__a17),
      (((-lava__a7)-lava__a9)+lava__a17))),select((lava__a20-22),select((lava__a20-21),((lava__a7+lava__a9)-lava__a17),
      ((lava__a9-lava__a7)-lava__a17)),select((lava__a20-23),((lava__a7-lava__a9)-lava__a17),
      (((-lava__a7)-lava__a9)-lava__a17)))),select((lava__a20-28),select((lava__a20-26),select((lava__a20-25),
      ((lava__a7+lava__a9)+lava__a3),((lava__a9-lava__a7)+lava__a3)),select((lava__a20-27),
      ((lava__a7-lava__a9)+lava__a3),(((-lava__a7)-lava__a9)+lava__a3))),select((lava__a20-30),select((lava__a20-29),
      ((lava__a7+lava__a9)-lava__a3),((lava__a9-lava__a7)-lava__a3)),select((lava__a20-31),
      ((lava__a7-lava__a9)-lava__a3),(((-lava__a7)-lava__a9)-lava__a3)))))),
  select((lava__a21-16),select((lava__a21-8),select((lava__a21-4),select((lava__a21-2),select((lava__a21-1),
      ((lava__a2+lava__a12)+lava__a17),((lava__a12-lava__a2)+lava__a17)),select((lava__a21-3),
      ((lava__a2-lava__a12)+lava__a17),(((-lava__a2)-lava__a12)+lava__a17))),select((lava__a21-6),select((lava__a21-5),
      ((lava__a2+lava__a12)-lava__a17),((lava__a12-lava__a2)-lava__a17)),select((lava__a21-7),
      ((lava__a2-lava__a12)-lava__a17),(((-lava__a2)-lava__a12)-lava__a17)))),select((lava__a21-12),
      select((lava__a21-10),select((lava__a21-9),((lava__a5+lava__a12)+lava__a17),((lava__a12-lava__a5)+lava__a17)),
      select((lava__a21-11),((lava__a5-lava__a12)+lava__a17),(((-lava__a5)-lava__a12)+lava__a17))),
      select((lava__a21-14),select((lava__a21-13),((lava__a5+lava__a12)-lava__a17),((lava__a12-lava__a5)-lava__a17)),
      select((lava__a21-15),((lava__a5-lava__a12)-lava__a17),(((-lava__a5)-lava__a12)-lava__a17))))),
      select((lava__a21-24),select((lava__a21-20),select((lava__a21-18),select((lava__a21-17),
      ((lava__a5+lava__a2)+lava__a17),((lava__a2-lava__a5)+lava__a17)),select((lava__a21-19),
      ((lava__a5-lava__a2)+lava__a17),(((-lava__a5)-lava__a2)+lava__a17))),select((lava__a21-22),select((lava__a21-21),
      ((lava__a5+lava__a2)-lava__a17),((lava__a2-lava__a5)-lava__a17)),select((lava__a21-23),
      ((lava__a5-lava__a2)-lava__a17),(((-lava__a5)-lava__a2)-lava__a17)))),select((lava__a21-28),select((lava__a21-26),
      select((lava__a21-25),((lava__a5+lava__a2)+lava__a12),((lava__a2-lava__a5)+lava__a12)),select((lava__a21-27),
      ((lava__a5-lava__a2)+lava__a12),(((-lava__a5)-lava__a2)+lava__a12))),select((lava__a21-30),select((lava__a21-29),
      ((lava__a5+lava__a2)-lava__a12),((lava__a2-lava__a5)-lava__a12)),select((lava__a21-31),
      ((lava__a5-lava__a2)-lava__a12),(((-lava__a5)-lava__a2)-lava__a12)))))),
  select((lava__a22-16),select((lava__a22-8),select((lava__a22-4),select((lava__a22-2),select((lava__a22-1),
      ((lava__a2+lava__a12)+lava__a17),((lava__a12-lava__a2)+lava__a17)),select((lava__a22-3),
      ((lava__a2-lava__a12)+lava__a17),(((-lava__a2)-lava__a12)+lava__a17))),select((lava__a22-6),select((lava__a22-5),
      ((lava__a2+lava__a12)-lava__a17),((lava__a12-lava__a2)-lava__a17)),select((lava__a22-7),
      ((lava__a2-lava__a12)-lava__a17),(((-lava__a2)-lava__a12)-lava__a17)))),select((lava__a22-12),
      select((lava__a22-10),select((lava__a22-9),((lava__a7+lava__a12)+lava__a17),((lava__a12-lava__a7)+lava__a17)),
      select((lava__a22-11),((lava__a7-lava__a12)+lava__a17),(((-lava__a7)-lava__a12)+lava__a17))),
      select((lava__a22-14),select((lava__a22-13),((lava__a7+lava__a12)-lava__a17),((lava__a12-lava__a7)-lava__a17)),
      select((lava__a22-15),((lava__a7-lava__a12)-lava__a17),(((-lava__a7)-lava__a12)-lava__a17))))),
      select((lava__a22-24),select((lava__a22-20),select((lava__a22-18),select((lava__a22-17),
      ((lava__a7+lava__a2)+lava__a17),((lava__a2-lava__a7)+lava__a17)),select((lava__a22-19),
      ((lava__a7-lava__a2)+lava__a17),(((-lava__a7)-lava__a2)+lava__a17))),select((lava__a22-22),select((lava__a22-21),
      ((lava__a7+lava__a2)-lava__a17),((lava__a2-lava__a7)-lava__a17)),select((lava__a22-23),
      ((lava__a7-lava__a2)-lava__a17),(((-lava__a7)-lava__a2)-lava__a17)))),select((lava__a22-28),select((lava__a22-26),
      select((lava__a22-25),((lava__a7+lava__a2)+lava__a12),((lava__a2-lava__a7)+lava__a12)),select((lava__a22-27),
      ((lava__a7-lava__a2)+lava__a12),(((-lava__a7)-lava__a2)+lava__a12))),select((lava__a22-30),select((lava__a22-29),
      ((lava__a7+lava__a2)-lava__a12),((lava__a2-lava__a7)-lava__a12)),select((lava__a22-31),
      ((lava__a7-lava__a2)-lava__a12),(((-lava__a7)-lava__a2)-lava__a12)))))),
  select((lava__a23-16),select((lava__a23-8),select((lava__a23-4),select((lava__a23-2),select((lava__a23-1),
      ((lava__a9+lava__a12)+lava__a17),((lava__a12-lava__a9)+lava__a17)),select((lava__a23-3),
      ((lava__a9-lava__a12)+lava__a17),(((-lava__a9)-lava__a12)+lava__a17))),select((lava__a23-6),select((lava__a23-5),
      ((lava__a9+lava__a12)-lava__a17),((lava__a12-lava__a9)-lava__a17)),select((lava__a23-7),
      ((lava__a9-lava__a12)-lava__a17),(((-lava__a9)-lava__a12)-lava__a17)))),select((lava__a23-12),
      select((lava__a23-10),select((lava__a23-9),((lava__a5+lava__a12)+lava__a17),((lava__a12-lava__a5)+lava__a17)),
      select((lava__a23-11),((lava__a5-lava__a12)+lava__a17),(((-lava__a5)-lava__a12)+lava__a17))),
      select((lava__a23-14),select((lava__a23-13),((lava__a5+lava__a12)-lava__a17),((lava__a12-lava__a5)-lava__a17)),
      select((lava__a23-15),((lava__a5-lava__a12)-lava__a17),(((-lava__a5)-lava__a12)-lava__a17))))),
      select((lava__a23-24),select((lava__a23-20),select((lava__a23-18),select((lava__a23-17),
      ((lava__a5+lava__a9)+lava__a17),((lava__a9-lava__a5)+lava__a17)),select((lava__a23-19),
      ((lava__a5-lava__a9)+lava__a17),(((-lava__a5)-lava__a9)+lava__a17))),select((lava__a23-22),select((lava__a23-21),
      ((lava__a5+lava__a9)-lava__a17),((lava__a9-lava__a5)-lava__a17)),select((lava__a23-23),
      ((lava__a5-lava__a9)-lava__a17),(((-lava__a5)-lava__a9)-lava__a17)))),select((lava__a23-28),select((lava__a23-26),
      select((lava__a23-25),((lava__a5+lava__a9)+lava__a12),((lava__a9-lava__a5)+lava__a12)),select((lava__a23-27),
      ((lava__a5-lava__a9)+lava__a12),(((-lava__a5)-lava__a9)+lava__a12))),select((lava__a23-30),select((lava__a23-29),
      ((lava__a5+lava__a9)-lava__a12),((lava__a9-lava__a5)-lava__a12)),select((lava__a23-31),
      ((lava__a5-lava__a9)-lava__a12),(((-lava__a5)-lava__a9)-lava__a12)))))),
  select((lava__a24-16),select((lava__a24-8),select((lava__a24-4),select((lava__a24-2),select((lava__a24-1),
      ((lava__a9+lava__a12)+lava__a17),((lava__a12-lava__a9)+lava__a17)),select((lava__a24-3),
      ((lava__a9-lava__a12)+lava__a17),(((-lava__a9)-lava__a12)+lava__a17))),select((lava__a24-6),select((lava__a24-5),
      ((lava__a9+lava__a12)-lava__a17),((lava__a12-lava__a9)-lava__a17)),select((lava__a24-7),
      ((lava__a9-lava__a12)-lava__a17),(((-lava__a9)-lava__a12)-lava__a17)))),select((lava__a24-12),
      select((lava__a24-10),select((lava__a24-9),((lava__a7+lava__a12)+lava__a17),((lava__a12-lava__a7)+lava__a17)),
      select((lava__a24-11),((lava__a7-lava__a12)+lava__a17),(((-lava__a7)-lava__a12)+lava__a17))),
      select((lava__a24-14),select((lava__a24-13),((lava__a7+lava__a12)-lava__a17),((lava__a12-lava__a7)-lava__a17)),
      select((lava__a24-15),((lava__a7-lava__a12)-lava__a17),(((-lava__a7)-lava__a12)-lava__a17))))),
      select((lava__a24-24),select((lava__a24-20),select((lava__a24-18),select((lava__a24-17),
      ((lava__a7+lava__a9)+lava__a17),((lava__a9-lava__a7)+lava__a17)),select((lava__a24-19),
      ((lava__a7-lava__a9)+lava__a17),(((-lava__a7)-lava__a9)+lava__a17))),select((lava__a24-22),select((lava__a24-21),
      ((lava__a7+lava__a9)-lava__a17),((lava__a9-lava__a7)-lava__a17)),select((lava__a24-23),
      ((lava__a7-lava__a9)-lava__a17),(((-lava__a7)-lava__a9)-lava__a17)))),select((lava__a24-28),select((lava__a24-26),
      select((lava__a24-25),((lava__a7+lava__a9)+lava__a12),((lava__a9-lava__a7)+lava__a12)),select((lava__a24-27),
      ((lava__a7-lava__a9)+lava__a12),(((-lava__a7)-lava__a9)+lava__a12))),select((lava__a24-30),select((lava__a24-29),
      ((lava__a7+lava__a9)-lava__a12),((lava__a9-lava__a7)-lava__a12)),select((lava__a24-31),
      ((lava__a7-lava__a9)-lava__a12),(((-lava__a7)-lava__a9)-lava__a12)))))))
}
#declare lava__c68 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8, lava__a9,
    lava__a10, lava__a11, lava__a12, lava__a13, lava__a14) {
  lava__c69(mod(mod(((((lava__a1+lava__a2)*34)+10)*(lava__a1+lava__a2)),289),32),
  lava__a3,
  lava__a4,
  lava__a5,
  lava__a6,
  mod(mod(((((lava__a7+lava__a2)*34)+10)*(lava__a7+lava__a2)),289),32),
  (lava__a6-1),
  mod(mod(((((lava__a8+lava__a2)*34)+10)*(lava__a8+lava__a2)),289),32),
  (lava__a3-1),
  mod(mod(((((lava__a9+lava__a2)*34)+10)*(lava__a9+lava__a2)),289),32),
  mod(mod(((((lava__a10+lava__a2)*34)+10)*(lava__a10+lava__a2)),289),32),
  (lava__a4-1),
  mod(mod(((((lava__a11+lava__a2)*34)+10)*(lava__a11+lava__a2)),289),32),
  mod(mod(((((lava__a12+lava__a2)*34)+10)*(lava__a12+lava__a2)),289),32),
  mod(mod(((((lava__a13+lava__a2)*34)+10)*(lava__a13+lava__a2)),289),32),
  mod(mod(((((lava__a1+lava__a14)*34)+10)*(lava__a1+lava__a14)),289),32),
  (lava__a5-1),
  mod(mod(((((lava__a7+lava__a14)*34)+10)*(lava__a7+lava__a14)),289),32),
  mod(mod(((((lava__a8+lava__a14)*34)+10)*(lava__a8+lava__a14)),289),32),
  mod(mod(((((lava__a9+lava__a14)*34)+10)*(lava__a9+lava__a14)),289),32),
  mod(mod(((((lava__a10+lava__a14)*34)+10)*(lava__a10+lava__a14)),289),32),
  mod(mod(((((lava__a11+lava__a14)*34)+10)*(lava__a11+lava__a14)),289),32),
  mod(mod(((((lava__a12+lava__a14)*34)+10)*(lava__a12+lava__a14)),289),32),
  mod(mod(((((lava__a13+lava__a14)*34)+10)*(lava__a13+lava__a14)),289),32))
}
#declare lava__c67 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8, lava__a9,
    lava__a10) {
  lava__c68(mod((((lava__a1*34)+10)*lava__a1),289),
  lava__a3,
  lava__a4,
  lava__a5,
  lava__a6,
  lava__a7,
  mod((((lava__a8*34)+10)*lava__a8),289),
  mod((((lava__a9*34)+10)*lava__a9),289),
  mod((((lava__a10*34)+10)*lava__a10),289),
  mod((((lava__a1*34)+44)*(lava__a1+1)),289),
  mod((((lava__a8*34)+44)*(lava__a8+1)),289),
  mod((((lava__a9*34)+44)*(lava__a9+1)),289),
  mod((((lava__a10*34)+44)*(lava__a10+1)),289),
  select(((lava__a3+1)-(lava__a2-0.5)),(lava__a3+1),0))
}
#declare lava__c66 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8,
    lava__a9) {
  lava__c67((mod((((lava__a1*34)+10)*lava__a1),289)+lava__a2),
  lava__a3,
  lava__a4,
  lava__a5,
  lava__a6,
  lava__a7,
  lava__a8,
  (mod((((lava__a9*34)+10)*lava__a9),289)+lava__a2),
  (mod((((lava__a1*34)+44)*(lava__a1+1)),289)+lava__a2),
  (mod((((lava__a9*34)+44)*(lava__a9+1)),289)+lava__a2))
}
#declare lava__c65 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7, lava__a8,
    lava__a9) {
  lava__c66((mod((((lava__a1*34)+10)*lava__a1),289)+lava__a2),
  lava__a3,
  lava__a4,
  lava__a5,
  lava__a6,
  lava__a7,
  lava__a8,
  lava__a9,
  (mod((((lava__a1*34)+44)*(lava__a1+1)),289)+lava__a2))
}
#declare lava__sn0 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5, lava__a6, lava__a7) {
  lava__c65(mod((floor(lava__a1)+lava__a5),289),
  mod((floor(lava__a2)+lava__a5),289),
  mod((floor(lava__a3)+lava__a5),289),
  lava__a6,
  mod((mod((floor(lava__a4)+lava__a7),lava__a6)+lava__a6),lava__a6),
  (lava__a2-floor(lava__a2)),
  (lava__a3-floor(lava__a3)),
  (lava__a4-floor(lava__a4)),
  (lava__a1-floor(lava__a1)))
}
// the texture at time lava__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro lava__at(lava__t, lava__k)
// texture value
#local lava__c75 = function(lava__a1, lava__a2, lava__a3) {
  (((((abs(lava__sn0(lava__a1,lava__a2,lava__a3,0.5,0,289,0))+(abs(lava__sn0((lava__a1*2),(lava__a2*2),(lava__a3*2),1,1,
      289,1))*0.5))+(abs(lava__sn0((lava__a1*4),(lava__a2*4),(lava__a3*4),2,2,289,
      2))*0.25))+(abs(lava__sn0((lava__a1*8),(lava__a2*8),(lava__a3*8),4,3,289,3))*0.125))+(abs(lava__sn0((lava__a1*16),
      (lava__a2*16),(lava__a3*16),8,4,289,4))*0.0625))*2.2)
}
#local lava__c74 = function(lava__a1, lava__a2, lava__a3, lava__a4, lava__a5) {
  lava__c75((((lava__a1+0.13333333333333333)+(((((lava__sn0(lava__a2,lava__a4,(lava__a5*1.2),0.3333333333333333,0,289,
      0)*0.5)+0.5)*2)-1)*0.15))*2),
  (((lava__a3+0.02666666666666667)+(((((lava__sn0(lava__a2,lava__a4,(lava__a5*1.2),0.3333333333333333,101,289,
      101)*0.5)+0.5)*2)-1)*0.15))*2),
  (((lava__a5+(((((lava__sn0(lava__a2,lava__a4,(lava__a5*1.2),0.3333333333333333,203,289,
      203)*0.5)+0.5)*2)-1)*0.15))*2)+0.37))
}
#local lava__value = function(x, y, z) {
  lava__c74(x,
  ((x+0.13333333333333333)*1.2),
  y,
  ((y+0.02666666666666667)*1.2),
  z)
}
// colour channel
#local lava__c78 = function(lava__a1, lava__a2) {
  select((lava__a2-2),select((lava__a2-1),
      ((((((lava__a1-lava__a2)*(-0.125))+0.125)*(lava__a1-lava__a2))*(lava__a1-lava__a2))+1),
      (((((lava__a1-lava__a2)*(-0.125))+(-0.125))*(lava__a1-lava__a2))+1)),select((lava__a2-3),
      (((((((lava__a1-lava__a2)*0.275)+(-0.4))*(lava__a1-lava__a2))+(-0.375))*(lava__a1-lava__a2))+0.75),
      (((((((lava__a1-lava__a2)*(-0.05000000000000001))+0.2)*(lava__a1-lava__a2))+(-0.35))*(lava__a1-lava__a2))+0.25)))
}
#local lava__c77 = function(lava__a1) {
  lava__c78(lava__a1,
  min(floor(lava__a1),3))
}
#local lava__c76 = function(lava__a1) {
  lava__c77((min(max(lava__a1,0),1)*4))
}
#local lava__r = function(x, y, z) {
  lava__c76(lava__value(x,y,z))
}
// colour channel
#local lava__c81 = function(lava__a1, lava__a2) {
  select((lava__a2-2),select((lava__a2-1),
      (((((((lava__a1-lava__a2)*0.18499999999999978)+(-0.38499999999999995))*(lava__a1-lava__a2))+(
      -0.19999999999999996))*(lava__a1-lava__a2))+0.95),
      (((((((lava__a1-lava__a2)*0.1800000000000001)+(-0.19500000000000006))*(lava__a1-lava__a2))+(-0.415))*(
      lava__a1-lava__a2))+0.55)),select((lava__a2-3),
      (((((((lava__a1-lava__a2)*(-0.11500000000000003))+0.28)*(lava__a1-lava__a2))+(-0.265))*(lava__a1-lava__a2))+0.12),
      (((((((lava__a1-lava__a2)*(-0.049999999999999996))+0.09999999999999999)*(lava__a1-lava__a2))+(
      -0.049999999999999996))*(lava__a1-lava__a2))+0.02)))
}
#local lava__c80 = function(lava__a1) {
  lava__c81(lava__a1,
  min(floor(lava__a1),3))
}
#local lava__c79 = function(lava__a1) {
  lava__c80((min(max(lava__a1,0),1)*4))
}
#local lava__g = function(x, y, z) {
  lava__c79(lava__value(x,y,z))
}
// colour channel
#local lava__c84 = function(lava__a1, lava__a2) {
  select((lava__a2-2),select((lava__a2-1),
      (((((((lava__a1-lava__a2)*0.425)+(-0.65))*(lava__a1-lava__a2))+(-0.225))*(lava__a1-lava__a2))+0.5),
      (((((((lava__a1-lava__a2)*(-0.175))+0.375)*(lava__a1-lava__a2))+(-0.25))*(lava__a1-lava__a2))+0.05)),
      select((lava__a2-3),
      ((((((lava__a1-lava__a2)*(-0.015000000000000001))+0.04)*(lava__a1-lava__a2))+(-0.025))*(lava__a1-lava__a2)),
      ((((((lava__a1-lava__a2)*(-0.019999999999999997))+0.03)*(lava__a1-lava__a2))+0.01)*(lava__a1-lava__a2))))
}
#local lava__c83 = function(lava__a1) {
  lava__c84(lava__a1,
  min(floor(lava__a1),3))
}
#local lava__c82 = function(lava__a1) {
  lava__c83((min(max(lava__a1,0),1)*4))
}
#local lava__b = function(x, y, z) {
  lava__c82(lava__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (lava__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, lava__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, lava__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, lava__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, lava__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, lava__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, lava__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, lava__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, lava__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, lava__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, lava__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, lava__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (lava__fn) #undef lava__fn #end
  #declare lava__fn = function(x, y, z) { lava__value(x, y, z) }
#break
#case (5)
  #ifdef (lava__fn) #undef lava__fn #end
  #declare lava__fn = function(x, y, z) { lava__r(x, y, z) }
#break
#case (6)
  #ifdef (lava__fn) #undef lava__fn #end
  #declare lava__fn = function(x, y, z) { lava__g(x, y, z) }
#break
#case (7)
  #ifdef (lava__fn) #undef lava__fn #end
  #declare lava__fn = function(x, y, z) { lava__b(x, y, z) }
#break
#case (8)
  #declare lava_value = function(x, y, z) { lava__value(x, y, z) }
  #declare lava_r = function(x, y, z) { lava__r(x, y, z) }
  #declare lava_g = function(x, y, z) { lava__g(x, y, z) }
  #declare lava_b = function(x, y, z) { lava__b(x, y, z) }
#break
#end
#end
#macro lava_pigment(lava__t) lava__at(lava__t, 0) #end
#macro lava_normal(lava__t) lava__at(lava__t, 1) #end
#macro lava_transmit(lava__t) lava__at(lava__t, 2) #end
#macro lava_density(lava__t) lava__at(lava__t, 3) #end
#macro lava_function(lava__t, lava__c)
  #if (lava__c < 0 | lava__c > 3 | lava__c != int(lava__c))
    #error "lava_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  lava__at(lava__t, 4 + lava__c)
  function(x, y, z) { lava__fn(x, y, z) }
#end
// the functions at the time the file is included
lava__at(0, 8)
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
    pigment { lava_pigment(0) }
    finish { ambient 1 diffuse 0 }
  }
}
