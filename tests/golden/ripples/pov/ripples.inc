// texanim: a texture for POV-Ray 3.7 (exact noise)
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with ripples_t__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   ripples_t_pigment(T): macro, the colour as a pigment:
//       pigment { ripples_t_pigment(0.5) }
//   ripples_t_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { ripples_t_transmit(0.5) }
//   ripples_t_normal(T): macro, the value as bumps:
//       normal { ripples_t_normal(0.5) 0.5 }
//   ripples_t_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { ripples_t_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   ripples_t_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = ripples_t_function(0.5, 0);
//   ripples_t_value(x, y, z), ripples_t_r(x, y, z),
//   ripples_t_g(x, y, z), ripples_t_b(x, y, z): those functions at the time when the
//       file is included: ntime if declared by then, else 0 (the
//       only names for which that order matters)
//   ripples_t__inc: declared by the file, which may be included more than once
// (Earlier includes declared ripples_t_pigment and ripples_t_normal as objects at the
// ntime when the file was included; write ripples_t_pigment(ntime) for those now.)
// Media: density { ripples_t_pigment(T) } fails (a density is not a pigment); use
// ripples_t_density(T) or the value under a colour map of one's own:
//   #declare F = ripples_t_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (ripples_t__inc)
#declare ripples_t__inc = 1;
// signed 4-D reference noise 0.64 n in [-1,1], periodic in w with the integer period wp; sm the seed mod 289, sw the
// seed mod wp
#declare ripples_t__c73 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3) {
  ((ripples_t__a1+(ripples_t__a2*(ripples_t__a3-ripples_t__a1)))*0.64)
}
#declare ripples_t__c72 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6) {
  ripples_t__c73((ripples_t__a2+(ripples_t__a3*(ripples_t__a4-ripples_t__a2))),
  (((ripples_t__a1*ripples_t__a1)*ripples_t__a1)*((ripples_t__a1*((ripples_t__a1*6)-15))+10)),
  (ripples_t__a5+(ripples_t__a3*(ripples_t__a6-ripples_t__a5))))
}
#declare ripples_t__c71 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9, ripples_t__a10, ripples_t__a11) {
  ripples_t__c72(ripples_t__a2,
  (ripples_t__a3+(ripples_t__a4*(ripples_t__a5-ripples_t__a3))),
  (((ripples_t__a1*ripples_t__a1)*ripples_t__a1)*((ripples_t__a1*((ripples_t__a1*6)-15))+10)),
  (ripples_t__a6+(ripples_t__a4*(ripples_t__a7-ripples_t__a6))),
  (ripples_t__a8+(ripples_t__a4*(ripples_t__a9-ripples_t__a8))),
  (ripples_t__a10+(ripples_t__a4*(ripples_t__a11-ripples_t__a10))))
}
#declare ripples_t__c70 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9, ripples_t__a10, ripples_t__a11, ripples_t__a12,
    ripples_t__a13, ripples_t__a14, ripples_t__a15, ripples_t__a16, ripples_t__a17, ripples_t__a18, ripples_t__a19,
    ripples_t__a20) {
  ripples_t__c71(ripples_t__a2,
  ripples_t__a3,
  (ripples_t__a4+(ripples_t__a5*(ripples_t__a6-ripples_t__a4))),
  (((ripples_t__a1*ripples_t__a1)*ripples_t__a1)*((ripples_t__a1*((ripples_t__a1*6)-15))+10)),
  (ripples_t__a7+(ripples_t__a5*(ripples_t__a8-ripples_t__a7))),
  (ripples_t__a9+(ripples_t__a5*(ripples_t__a10-ripples_t__a9))),
  (ripples_t__a11+(ripples_t__a5*(ripples_t__a12-ripples_t__a11))),
  (ripples_t__a13+(ripples_t__a5*(ripples_t__a14-ripples_t__a13))),
  (ripples_t__a15+(ripples_t__a5*(ripples_t__a16-ripples_t__a15))),
  (ripples_t__a17+(ripples_t__a5*(ripples_t__a18-ripples_t__a17))),
  (ripples_t__a19+(ripples_t__a5*(ripples_t__a20-ripples_t__a19))))
}
#declare ripples_t__c69 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9, ripples_t__a10, ripples_t__a11, ripples_t__a12,
    ripples_t__a13, ripples_t__a14, ripples_t__a15, ripples_t__a16, ripples_t__a17, ripples_t__a18, ripples_t__a19,
    ripples_t__a20, ripples_t__a21, ripples_t__a22, ripples_t__a23, ripples_t__a24) {
  ripples_t__c70(ripples_t__a2,
  ripples_t__a3,
  ripples_t__a4,
  select((ripples_t__a1-16),select((ripples_t__a1-8),select((ripples_t__a1-4),select((ripples_t__a1-2),
      select((ripples_t__a1-1),((ripples_t__a2+ripples_t__a3)+ripples_t__a4),
      ((ripples_t__a3-ripples_t__a2)+ripples_t__a4)),select((ripples_t__a1-3),
      ((ripples_t__a2-ripples_t__a3)+ripples_t__a4),(((-ripples_t__a2)-ripples_t__a3)+ripples_t__a4))),
      select((ripples_t__a1-6),select((ripples_t__a1-5),((ripples_t__a2+ripples_t__a3)-ripples_t__a4),
      ((ripples_t__a3-ripples_t__a2)-ripples_t__a4)),select((ripples_t__a1-7),
      ((ripples_t__a2-ripples_t__a3)-ripples_t__a4),(((-ripples_t__a2)-ripples_t__a3)-ripples_t__a4)))),
      select((ripples_t__a1-12),select((ripples_t__a1-10),select((ripples_t__a1-9),
      ((ripples_t__a5+ripples_t__a3)+ripples_t__a4),((ripples_t__a3-ripples_t__a5)+ripples_t__a4)),
      select((ripples_t__a1-11),((ripples_t__a5-ripples_t__a3)+ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a3)+ripples_t__a4))),select((ripples_t__a1-14),select((ripples_t__a1-13),
      ((ripples_t__a5+ripples_t__a3)-ripples_t__a4),((ripples_t__a3-ripples_t__a5)-ripples_t__a4)),
      select((ripples_t__a1-15),((ripples_t__a5-ripples_t__a3)-ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a3)-ripples_t__a4))))),select((ripples_t__a1-24),select((ripples_t__a1-20),
      select((ripples_t__a1-18),select((ripples_t__a1-17),((ripples_t__a5+ripples_t__a2)+ripples_t__a4),
      ((ripples_t__a2-ripples_t__a5)+ripples_t__a4)),select((ripples_t__a1-19),
      ((ripples_t__a5-ripples_t__a2)+ripples_t__a4),(((-ripples_t__a5)-ripples_t__a2)+ripples_t__a4))),
      select((ripples_t__a1-22),select((ripples_t__a1-21),((ripples_t__a5+ripples_t__a2)-ripples_t__a4),
      ((ripples_t__a2-ripples_t__a5)-ripples_t__a4)),select((ripples_t__a1-23),
      ((ripples_t__a5-ripples_t__a2)-ripples_t__a4),(((-ripples_t__a5)-ripples_t__a2)-ripples_t__a4)))),
      select((ripples_t__a1-28),select((ripples_t__a1-26),select((ripples_t__a1-25),
      ((ripples_t__a5+ripples_t__a2)+ripples_t__a3),((ripples_t__a2-ripples_t__a5)+ripples_t__a3)),
      select((ripples_t__a1-27),((ripples_t__a5-ripples_t__a2)+ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a2)+ripples_t__a3))),select((ripples_t__a1-30),select((ripples_t__a1-29),
      ((ripples_t__a5+ripples_t__a2)-ripples_t__a3),((ripples_t__a2-ripples_t__a5)-ripples_t__a3)),
      select((ripples_t__a1-31),((ripples_t__a5-ripples_t__a2)-ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a2)-ripples_t__a3)))))),
  (((ripples_t__a5*ripples_t__a5)*ripples_t__a5)*((ripples_t__a5*((ripples_t__a5*6)-15))+10)),
  select((ripples_t__a6-16),select((ripples_t__a6-8),select((ripples_t__a6-4),select((ripples_t__a6-2),
      select((ripples_t__a6-1),((ripples_t__a2+ripples_t__a3)+ripples_t__a4),
      ((ripples_t__a3-ripples_t__a2)+ripples_t__a4)),select((ripples_t__a6-3),
      ((ripples_t__a2-ripples_t__a3)+ripples_t__a4),(((-ripples_t__a2)-ripples_t__a3)+ripples_t__a4))),
      select((ripples_t__a6-6),select((ripples_t__a6-5),((ripples_t__a2+ripples_t__a3)-ripples_t__a4),
      ((ripples_t__a3-ripples_t__a2)-ripples_t__a4)),select((ripples_t__a6-7),
      ((ripples_t__a2-ripples_t__a3)-ripples_t__a4),(((-ripples_t__a2)-ripples_t__a3)-ripples_t__a4)))),
      select((ripples_t__a6-12),select((ripples_t__a6-10),select((ripples_t__a6-9),
      ((ripples_t__a7+ripples_t__a3)+ripples_t__a4),((ripples_t__a3-ripples_t__a7)+ripples_t__a4)),
      select((ripples_t__a6-11),((ripples_t__a7-ripples_t__a3)+ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a3)+ripples_t__a4))),select((ripples_t__a6-14),select((ripples_t__a6-13),
      ((ripples_t__a7+ripples_t__a3)-ripples_t__a4),((ripples_t__a3-ripples_t__a7)-ripples_t__a4)),
      select((ripples_t__a6-15),((ripples_t__a7-ripples_t__a3)-ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a3)-ripples_t__a4))))),select((ripples_t__a6-24),select((ripples_t__a6-20),
      select((ripples_t__a6-18),select((ripples_t__a6-17),((ripples_t__a7+ripples_t__a2)+ripples_t__a4),
      ((ripples_t__a2-ripples_t__a7)+ripples_t__a4)),select((ripples_t__a6-19),
      ((ripples_t__a7-ripples_t__a2)+ripples_t__a4),(((-ripples_t__a7)-ripples_t__a2)+ripples_t__a4))),
      select((ripples_t__a6-22),select((ripples_t__a6-21),((ripples_t__a7+ripples_t__a2)-ripples_t__a4),
      ((ripples_t__a2-ripples_t__a7)-ripples_t__a4)),select((ripples_t__a6-23),
      ((ripples_t__a7-ripples_t__a2)-ripples_t__a4),(((-ripples_t__a7)-ripples_t__a2)-ripples_t__a4)))),
      select((ripples_t__a6-28),select((ripples_t__a6-26),select((ripples_t__a6-25),
      ((ripples_t__a7+ripples_t__a2)+ripples_t__a3),((ripples_t__a2-ripples_t__a7)+ripples_t__a3)),
      select((ripples_t__a6-27),((ripples_t__a7-ripples_t__a2)+ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a2)+ripples_t__a3))),select((ripples_t__a6-30),select((ripples_t__a6-29),
      ((ripples_t__a7+ripples_t__a2)-ripples_t__a3),((ripples_t__a2-ripples_t__a7)-ripples_t__a3)),
      select((ripples_t__a6-31),((ripples_t__a7-ripples_t__a2)-ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a2)-ripples_t__a3)))))),
  select((ripples_t__a8-16),select((ripples_t__a8-8),select((ripples_t__a8-4),select((ripples_t__a8-2),
      select((ripples_t__a8-1),((ripples_t__a9+ripples_t__a3)+ripples_t__a4),
      ((ripples_t__a3-ripples_t__a9)+ripples_t__a4)),select((ripples_t__a8-3),
      ((ripples_t__a9-ripples_t__a3)+ripples_t__a4),(((-ripples_t__a9)-ripples_t__a3)+ripples_t__a4))),
      select((ripples_t__a8-6),select((ripples_t__a8-5),((ripples_t__a9+ripples_t__a3)-ripples_t__a4),
      ((ripples_t__a3-ripples_t__a9)-ripples_t__a4)),select((ripples_t__a8-7),
      ((ripples_t__a9-ripples_t__a3)-ripples_t__a4),(((-ripples_t__a9)-ripples_t__a3)-ripples_t__a4)))),
      select((ripples_t__a8-12),select((ripples_t__a8-10),select((ripples_t__a8-9),
      ((ripples_t__a5+ripples_t__a3)+ripples_t__a4),((ripples_t__a3-ripples_t__a5)+ripples_t__a4)),
      select((ripples_t__a8-11),((ripples_t__a5-ripples_t__a3)+ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a3)+ripples_t__a4))),select((ripples_t__a8-14),select((ripples_t__a8-13),
      ((ripples_t__a5+ripples_t__a3)-ripples_t__a4),((ripples_t__a3-ripples_t__a5)-ripples_t__a4)),
      select((ripples_t__a8-15),((ripples_t__a5-ripples_t__a3)-ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a3)-ripples_t__a4))))),select((ripples_t__a8-24),select((ripples_t__a8-20),
      select((ripples_t__a8-18),select((ripples_t__a8-17),((ripples_t__a5+ripples_t__a9)+ripples_t__a4),
      ((ripples_t__a9-ripples_t__a5)+ripples_t__a4)),select((ripples_t__a8-19),
      ((ripples_t__a5-ripples_t__a9)+ripples_t__a4),(((-ripples_t__a5)-ripples_t__a9)+ripples_t__a4))),
      select((ripples_t__a8-22),select((ripples_t__a8-21),((ripples_t__a5+ripples_t__a9)-ripples_t__a4),
      ((ripples_t__a9-ripples_t__a5)-ripples_t__a4)),select((ripples_t__a8-23),
      ((ripples_t__a5-ripples_t__a9)-ripples_t__a4),(((-ripples_t__a5)-ripples_t__a9)-ripples_t__a4)))),
      select((ripples_t__a8-28),select((ripples_t__a8-26),select((ripples_t__a8-25),
      ((ripples_t__a5+ripples_t__a9)+ripples_t__a3),((ripples_t__a9-ripples_t__a5)+ripples_t__a3)),
      select((ripples_t__a8-27),((ripples_t__a5-ripples_t__a9)+ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a9)+ripples_t__a3))),select((ripples_t__a8-30),select((ripples_t__a8-29),
      ((ripples_t__a5+ripples_t__a9)-ripples_t__a3),((ripples_t__a9-ripples_t__a5)-ripples_t__a3)),
      select((ripples_t__a8-31),((ripples_t__a5-ripples_t__a9)-ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a9)-ripples_t__a3)))))),
  select((ripples_t__a10-16),select((ripples_t__a10-8),select((ripples_t__a10-4),select((ripples_t__a10-2),
      select((ripples_t__a10-1),((ripples_t__a9+ripples_t__a3)+ripples_t__a4),
      ((ripples_t__a3-ripples_t__a9)+ripples_t__a4)),select((ripples_t__a10-3),
      ((ripples_t__a9-ripples_t__a3)+ripples_t__a4),(((-ripples_t__a9)-ripples_t__a3)+ripples_t__a4))),
      select((ripples_t__a10-6),select((ripples_t__a10-5),((ripples_t__a9+ripples_t__a3)-ripples_t__a4),
      ((ripples_t__a3-ripples_t__a9)-ripples_t__a4)),select((ripples_t__a10-7),
      ((ripples_t__a9-ripples_t__a3)-ripples_t__a4),(((-ripples_t__a9)-ripples_t__a3)-ripples_t__a4)))),
      select((ripples_t__a10-12),select((ripples_t__a10-10),select((ripples_t__a10-9),
      ((ripples_t__a7+ripples_t__a3)+ripples_t__a4),((ripples_t__a3-ripples_t__a7)+ripples_t__a4)),
      select((ripples_t__a10-11),((ripples_t__a7-ripples_t__a3)+ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a3)+ripples_t__a4))),select((ripples_t__a10-14),select((ripples_t__a10-13),
      ((ripples_t__a7+ripples_t__a3)-ripples_t__a4),((ripples_t__a3-ripples_t__a7)-ripples_t__a4)),
      select((ripples_t__a10-15),((ripples_t__a7-ripples_t__a3)-ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a3)-ripples_t__a4))))),select((ripples_t__a10-24),select((ripples_t__a10-20),
      select((ripples_t__a10-18),select((ripples_t__a10-17),((ripples_t__a7+ripples_t__a9)+ripples_t__a4),
      ((ripples_t__a9-ripples_t__a7)+ripples_t__a4)),select((ripples_t__a10-19),
      ((ripples_t__a7-ripples_t__a9)+ripples_t__a4),(((-ripples_t__a7)-ripples_t__a9)+ripples_t__a4))),
      select((ripples_t__a10-22),select((ripples_t__a10-21),((ripples_t__a7+ripples_t__a9)-ripples_t__a4),
      ((ripples_t__a9-ripples_t__a7)-ripples_t__a4)),select((ripples_t__a10-23),
      ((ripples_t__a7-ripples_t__a9)-ripples_t__a4),(((-ripples_t__a7)-ripples_t__a9)-ripples_t__a4)))),
      select((ripples_t__a10-28),select((ripples_t__a10-26),select((ripples_t__a10-25),
      ((ripples_t__a7+ripples_t__a9)+ripples_t__a3),((ripples_t__a9-ripples_t__a7)+ripples_t__a3)),
      select((ripples_t__a10-27),((ripples_t__a7-ripples_t__a9)+ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a9)+ripples_t__a3))),select((ripples_t__a10-30),select((ripples_t__a10-29),
      ((ripples_t__a7+ripples_t__a9)-ripples_t__a3),((ripples_t__a9-ripples_t__a7)-ripples_t__a3)),
      select((ripples_t__a10-31),((ripples_t__a7-ripples_t__a9)-ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a9)-ripples_t__a3)))))),
  select((ripples_t__a11-16),select((ripples_t__a11-8),select((ripples_t__a11-4),select((ripples_t__a11-2),
      select((ripples_t__a11-1),((ripples_t__a2+ripples_t__a12)+ripples_t__a4),
      ((ripples_t__a12-ripples_t__a2)+ripples_t__a4)),select((ripples_t__a11-3),
      ((ripples_t__a2-ripples_t__a12)+ripples_t__a4),(((-ripples_t__a2)-ripples_t__a12)+ripples_t__a4))),
      select((ripples_t__a11-6),select((ripples_t__a11-5),((ripples_t__a2+ripples_t__a12)-ripples_t__a4),
      ((ripples_t__a12-ripples_t__a2)-ripples_t__a4)),select((ripples_t__a11-7),
      ((ripples_t__a2-ripples_t__a12)-ripples_t__a4),(((-ripples_t__a2)-ripples_t__a12)-ripples_t__a4)))),
      select((ripples_t__a11-12),select((ripples_t__a11-10),select((ripples_t__a11-9),
      ((ripples_t__a5+ripples_t__a12)+ripples_t__a4),((ripples_t__a12-ripples_t__a5)+ripples_t__a4)),
      select((ripples_t__a11-11),((ripples_t__a5-ripples_t__a12)+ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a12)+ripples_t__a4))),select((ripples_t__a11-14),select((ripples_t__a11-13),
      ((ripples_t__a5+ripples_t__a12)-ripples_t__a4),((ripples_t__a12-ripples_t__a5)-ripples_t__a4)),
      select((ripples_t__a11-15),((ripples_t__a5-ripples_t__a12)-ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a12)-ripples_t__a4))))),select((ripples_t__a11-24),select((ripples_t__a11-20),
      select((ripples_t__a11-18),select((ripples_t__a11-17),((ripples_t__a5+ripples_t__a2)+ripples_t__a4),
      ((ripples_t__a2-ripples_t__a5)+ripples_t__a4)),select((ripples_t__a11-19),
      ((ripples_t__a5-ripples_t__a2)+ripples_t__a4),(((-ripples_t__a5)-ripples_t__a2)+ripples_t__a4))),
      select((ripples_t__a11-22),select((ripples_t__a11-21),((ripples_t__a5+ripples_t__a2)-ripples_t__a4),
      ((ripples_t__a2-ripples_t__a5)-ripples_t__a4)),select((ripples_t__a11-23),
      ((ripples_t__a5-ripples_t__a2)-ripples_t__a4),(((-ripples_t__a5)-ripples_t__a2)-ripples_t__a4)))),
      select((ripples_t__a11-28),select((ripples_t__a11-26),select((ripples_t__a11-25),
      ((ripples_t__a5+ripples_t__a2)+ripples_t__a12),((ripples_t__a2-ripples_t__a5)+ripples_t__a12)),
      select((ripples_t__a11-27),((ripples_t__a5-ripples_t__a2)+ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a2)+ripples_t__a12))),select((ripples_t__a11-30),select((ripples_t__a11-29),
      ((ripples_t__a5+ripples_t__a2)-ripples_t__a12),((ripples_t__a2-ripples_t__a5)-ripples_t__a12)),
      select((ripples_t__a11-31),((ripples_t__a5-ripples_t__a2)-ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a2)-ripples_t__a12)))))),
  select((ripples_t__a13-16),select((ripples_t__a13-8),select((ripples_t__a13-4),select((ripples_t__a13-2),
      select((ripples_t__a13-1),((ripples_t__a2+ripples_t__a12)+ripples_t__a4),
      ((ripples_t__a12-ripples_t__a2)+ripples_t__a4)),select((ripples_t__a13-3),
      ((ripples_t__a2-ripples_t__a12)+ripples_t__a4),(((-ripples_t__a2)-ripples_t__a12)+ripples_t__a4))),
      select((ripples_t__a13-6),select((ripples_t__a13-5),((ripples_t__a2+ripples_t__a12)-ripples_t__a4),
      ((ripples_t__a12-ripples_t__a2)-ripples_t__a4)),select((ripples_t__a13-7),
      ((ripples_t__a2-ripples_t__a12)-ripples_t__a4),(((-ripples_t__a2)-ripples_t__a12)-ripples_t__a4)))),
      select((ripples_t__a13-12),select((ripples_t__a13-10),select((ripples_t__a13-9),
      ((ripples_t__a7+ripples_t__a12)+ripples_t__a4),((ripples_t__a12-ripples_t__a7)+ripples_t__a4)),
      select((ripples_t__a13-11),((ripples_t__a7-ripples_t__a12)+ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a12)+ripples_t__a4))),select((ripples_t__a13-14),select((ripples_t__a13-13),
      ((ripples_t__a7+ripples_t__a12)-ripples_t__a4),((ripples_t__a12-ripples_t__a7)-ripples_t__a4)),
      select((ripples_t__a13-15),((ripples_t__a7-ripples_t__a12)-ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a12)-ripples_t__a4))))),select((ripples_t__a13-24),select((ripples_t__a13-20),
      select((ripples_t__a13-18),select((ripples_t__a13-17),((ripples_t__a7+ripples_t__a2)+ripples_t__a4),
      ((ripples_t__a2-ripples_t__a7)+ripples_t__a4)),select((ripples_t__a13-19),
      ((ripples_t__a7-ripples_t__a2)+ripples_t__a4),(((-ripples_t__a7)-ripples_t__a2)+ripples_t__a4))),
      select((ripples_t__a13-22),select((ripples_t__a13-21),((ripples_t__a7+ripples_t__a2)-ripples_t__a4),
      ((ripples_t__a2-ripples_t__a7)-ripples_t__a4)),select((ripples_t__a13-23),
      ((ripples_t__a7-ripples_t__a2)-ripples_t__a4),(((-ripples_t__a7)-ripples_t__a2)-ripples_t__a4)))),
      select((ripples_t__a13-28),select((ripples_t__a13-26),select((ripples_t__a13-25),
      ((ripples_t__a7+ripples_t__a2)+ripples_t__a12),((ripples_t__a2-ripples_t__a7)+ripples_t__a12)),
      select((ripples_t__a13-27),((ripples_t__a7-ripples_t__a2)+ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a2)+ripples_t__a12))),select((ripples_t__a13-30),select((ripples_t__a13-29),
      ((ripples_t__a7+ripples_t__a2)-ripples_t__a12),((ripples_t__a2-ripples_t__a7)-ripples_t__a12)),
      select((ripples_t__a13-31),((ripples_t__a7-ripples_t__a2)-ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a2)-ripples_t__a12)))))),
  select((ripples_t__a14-16),select((ripples_t__a14-8),select((ripples_t__a14-4),select((ripples_t__a14-2),
      select((ripples_t__a14-1),((ripples_t__a9+ripples_t__a12)+ripples_t__a4),
      ((ripples_t__a12-ripples_t__a9)+ripples_t__a4)),select((ripples_t__a14-3),
      ((ripples_t__a9-ripples_t__a12)+ripples_t__a4),(((-ripples_t__a9)-ripples_t__a12)+ripples_t__a4))),
      select((ripples_t__a14-6),select((ripples_t__a14-5),((ripples_t__a9+ripples_t__a12)-ripples_t__a4),
      ((ripples_t__a12-ripples_t__a9)-ripples_t__a4)),select((ripples_t__a14-7),
      ((ripples_t__a9-ripples_t__a12)-ripples_t__a4),(((-ripples_t__a9)-ripples_t__a12)-ripples_t__a4)))),
      select((ripples_t__a14-12),select((ripples_t__a14-10),select((ripples_t__a14-9),
      ((ripples_t__a5+ripples_t__a12)+ripples_t__a4),((ripples_t__a12-ripples_t__a5)+ripples_t__a4)),
      select((ripples_t__a14-11),((ripples_t__a5-ripples_t__a12)+ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a12)+ripples_t__a4))),select((ripples_t__a14-14),select((ripples_t__a14-13),
      ((ripples_t__a5+ripples_t__a12)-ripples_t__a4),((ripples_t__a12-ripples_t__a5)-ripples_t__a4)),
      select((ripples_t__a14-15),((ripples_t__a5-ripples_t__a12)-ripples_t__a4),
      (((-ripples_t__a5)-ripples_t__a12)-ripples_t__a4))))),select((ripples_t__a14-24),select((ripples_t__a14-20),
      select((ripples_t__a14-18),select((ripples_t__a14-17),((ripples_t__a5+ripples_t__a9)+ripples_t__a4),
      ((ripples_t__a9-ripples_t__a5)+ripples_t__a4)),select((ripples_t__a14-19),
      ((ripples_t__a5-ripples_t__a9)+ripples_t__a4),(((-ripples_t__a5)-ripples_t__a9)+ripples_t__a4))),
      select((ripples_t__a14-22),select((ripples_t__a14-21),((ripples_t__a5+ripples_t__a9)-ripples_t__a4),
      ((ripples_t__a9-ripples_t__a5)-ripples_t__a4)),select((ripples_t__a14-23),
      ((ripples_t__a5-ripples_t__a9)-ripples_t__a4),(((-ripples_t__a5)-ripples_t__a9)-ripples_t__a4)))),
      select((ripples_t__a14-28),select((ripples_t__a14-26),select((ripples_t__a14-25),
      ((ripples_t__a5+ripples_t__a9)+ripples_t__a12),((ripples_t__a9-ripples_t__a5)+ripples_t__a12)),
      select((ripples_t__a14-27),((ripples_t__a5-ripples_t__a9)+ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a9)+ripples_t__a12))),select((ripples_t__a14-30),select((ripples_t__a14-29),
      ((ripples_t__a5+ripples_t__a9)-ripples_t__a12),((ripples_t__a9-ripples_t__a5)-ripples_t__a12)),
      select((ripples_t__a14-31),((ripples_t__a5-ripples_t__a9)-ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a9)-ripples_t__a12)))))),
  select((ripples_t__a15-16),select((ripples_t__a15-8),select((ripples_t__a15-4),select((ripples_t__a15-2),
      select((ripples_t__a15-1),((ripples_t__a9+ripples_t__a12)+ripples_t__a4),
      ((ripples_t__a12-ripples_t__a9)+ripples_t__a4)),select((ripples_t__a15-3),
      ((ripples_t__a9-ripples_t__a12)+ripples_t__a4),(((-ripples_t__a9)-ripples_t__a12)+ripples_t__a4))),
      select((ripples_t__a15-6),select((ripples_t__a15-5),((ripples_t__a9+ripples_t__a12)-ripples_t__a4),
      ((ripples_t__a12-ripples_t__a9)-ripples_t__a4)),select((ripples_t__a15-7),
      ((ripples_t__a9-ripples_t__a12)-ripples_t__a4),(((-ripples_t__a9)-ripples_t__a12)-ripples_t__a4)))),
      select((ripples_t__a15-12),select((ripples_t__a15-10),select((ripples_t__a15-9),
      ((ripples_t__a7+ripples_t__a12)+ripples_t__a4),((ripples_t__a12-ripples_t__a7)+ripples_t__a4)),
      select((ripples_t__a15-11),((ripples_t__a7-ripples_t__a12)+ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a12)+ripples_t__a4))),select((ripples_t__a15-14),select((ripples_t__a15-13),
      ((ripples_t__a7+ripples_t__a12)-ripples_t__a4),((ripples_t__a12-ripples_t__a7)-ripples_t__a4)),
      select((ripples_t__a15-15),((ripples_t__a7-ripples_t__a12)-ripples_t__a4),
      (((-ripples_t__a7)-ripples_t__a12)-ripples_t__a4))))),select((ripples_t__a15-24),select((ripples_t__a15-20),
      select((ripples_t__a15-18),select((ripples_t__a15-17),((ripples_t__a7+ripples_t__a9)+ripples_t__a4),
      ((ripples_t__a9-ripples_t__a7)+ripples_t__a4)),select((ripples_t__a15-19),
      ((ripples_t__a7-ripples_t__a9)+ripples_t__a4),(((-ripples_t__a7)-ripples_t__a9)+ripples_t__a4))),
      select((ripples_t__a15-22),select((ripples_t__a15-21),((ripples_t__a7+ripples_t__a9)-ripples_t__a4),
      ((ripples_t__a9-ripples_t__a7)-ripples_t__a4)),select((ripples_t__a15-23),
      ((ripples_t__a7-ripples_t__a9)-ripples_t__a4),(((-ripples_t__a7)-ripples_t__a9)-ripples_t__a4)))),
      select((ripples_t__a15-28),select((ripples_t__a15-26),select((ripples_t__a15-25),
      ((ripples_t__a7+ripples_t__a9)+ripples_t__a12),((ripples_t__a9-ripples_t__a7)+ripples_t__a12)),
      select((ripples_t__a15-27),((ripples_t__a7-ripples_t__a9)+ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a9)+ripples_t__a12))),select((ripples_t__a15-30),select((ripples_t__a15-29),
      ((ripples_t__a7+ripples_t__a9)-ripples_t__a12),((ripples_t__a9-ripples_t__a7)-ripples_t__a12)),
      select((ripples_t__a15-31),((ripples_t__a7-ripples_t__a9)-ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a9)-ripples_t__a12)))))),
  select((ripples_t__a16-16),select((ripples_t__a16-8),select((ripples_t__a16-4),select((ripples_t__a16-2),
      select((ripples_t__a16-1),((ripples_t__a2+ripples_t__a3)+ripples_t__a17),
      ((ripples_t__a3-ripples_t__a2)+ripples_t__a17)),select((ripples_t__a16-3),
      ((ripples_t__a2-ripples_t__a3)+ripples_t__a17),(((-ripples_t__a2)-ripples_t__a3)+ripples_t__a17))),
      select((ripples_t__a16-6),select((ripples_t__a16-5),((ripples_t__a2+ripples_t__a3)-ripples_t__a17),
      ((ripples_t__a3-ripples_t__a2)-ripples_t__a17)),select((ripples_t__a16-7),
      ((ripples_t__a2-ripples_t__a3)-ripples_t__a17),(((-ripples_t__a2)-ripples_t__a3)-ripples_t__a17)))),
      select((ripples_t__a16-12),select((ripples_t__a16-10),select((ripples_t__a16-9),
      ((ripples_t__a5+ripples_t__a3)+ripples_t__a17),((ripples_t__a3-ripples_t__a5)+ripples_t__a17)),
      select((ripples_t__a16-11),((ripples_t__a5-ripples_t__a3)+ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a3)+ripples_t__a17))),select((ripples_t__a16-14),select((ripples_t__a16-13),
      ((ripples_t__a5+ripples_t__a3)-ripples_t__a17),((ripples_t__a3-ripples_t__a5)-ripples_t__a17)),
      select((ripples_t__a16-15),((ripples_t__a5-ripples_t__a3)-ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a3)-ripples_t__a17))))),select((ripples_t__a16-24),select((ripples_t__a16-20),
      select((ripples_t__a16-18),select((ripples_t__a16-17),((ripples_t__a5+ripples_t__a2)+ripples_t__a17),
      ((ripples_t__a2-ripples_t__a5)+ripples_t__a17)),select((ripples_t__a16-19),
      ((ripples_t__a5-ripples_t__a2)+ripples_t__a17),(((-ripples_t__a5)-ripples_t__a2)+ripples_t__a17))),
      select((ripples_t__a16-22),select((ripples_t__a16-21),((ripples_t__a5+ripples_t__a2)-ripples_t__a17),
      ((ripples_t__a2-ripples_t__a5)-ripples_t__a17)),select((ripples_t__a16-23),
      ((ripples_t__a5-ripples_t__a2)-ripples_t__a17),(((-ripples_t__a5)-ripples_t__a2)-ripples_t__a17)))),
      select((ripples_t__a16-28),select((ripples_t__a16-26),select((ripples_t__a16-25),
      ((ripples_t__a5+ripples_t__a2)+ripples_t__a3),((ripples_t__a2-ripples_t__a5)+ripples_t__a3)),
      select((ripples_t__a16-27),((ripples_t__a5-ripples_t__a2)+ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a2)+ripples_t__a3))),select((ripples_t__a16-30),select((ripples_t__a16-29),
      ((ripples_t__a5+ripples_t__a2)-ripples_t__a3),((ripples_t__a2-ripples_t__a5)-ripples_t__a3)),
      select((ripples_t__a16-31),((ripples_t__a5-ripples_t__a2)-ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a2)-ripples_t__a3)))))),
  select((ripples_t__a18-16),select((ripples_t__a18-8),select((ripples_t__a18-4),select((ripples_t__a18-2),
      select((ripples_t__a18-1),((ripples_t__a2+ripples_t__a3)+ripples_t__a17),
      ((ripples_t__a3-ripples_t__a2)+ripples_t__a17)),select((ripples_t__a18-3),
      ((ripples_t__a2-ripples_t__a3)+ripples_t__a17),(((-ripples_t__a2)-ripples_t__a3)+ripples_t__a17))),
      select((ripples_t__a18-6),select((ripples_t__a18-5),((ripples_t__a2+ripples_t__a3)-ripples_t__a17),
      ((ripples_t__a3-ripples_t__a2)-ripples_t__a17)),select((ripples_t__a18-7),
      ((ripples_t__a2-ripples_t__a3)-ripples_t__a17),(((-ripples_t__a2)-ripples_t__a3)-ripples_t__a17)))),
      select((ripples_t__a18-12),select((ripples_t__a18-10),select((ripples_t__a18-9),
      ((ripples_t__a7+ripples_t__a3)+ripples_t__a17),((ripples_t__a3-ripples_t__a7)+ripples_t__a17)),
      select((ripples_t__a18-11),((ripples_t__a7-ripples_t__a3)+ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a3)+ripples_t__a17))),select((ripples_t__a18-14),select((ripples_t__a18-13),
      ((ripples_t__a7+ripples_t__a3)-ripples_t__a17),((ripples_t__a3-ripples_t__a7)-ripples_t__a17)),
      select((ripples_t__a18-15),((ripples_t__a7-ripples_t__a3)-ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a3)-ripples_t__a17))))),select((ripples_t__a18-24),select((ripples_t__a18-20),
      select((ripples_t__a18-18),select((ripples_t__a18-17),((ripples_t__a7+ripples_t__a2)+ripples_t__a17),
      ((ripples_t__a2-ripples_t__a7)+ripples_t__a17)),select((ripples_t__a18-19),
      ((ripples_t__a7-ripples_t__a2)+ripples_t__a17),(((-ripples_t__a7)-ripples_t__a2)+ripples_t__a17))),
      select((ripples_t__a18-22),select((ripples_t__a18-21),((ripples_t__a7+ripples_t__a2)-ripples_t__a17),
      ((ripples_t__a2-ripples_t__a7)-ripples_t__a17)),select((ripples_t__a18-23),
      ((ripples_t__a7-ripples_t__a2)-ripples_t__a17),(((-ripples_t__a7)-ripples_t__a2)-ripples_t__a17)))),
      select((ripples_t__a18-28),select((ripples_t__a18-26),select((ripples_t__a18-25),
      ((ripples_t__a7+ripples_t__a2)+ripples_t__a3),((ripples_t__a2-ripples_t__a7)+ripples_t__a3)),
      select((ripples_t__a18-27),((ripples_t__a7-ripples_t__a2)+ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a2)+ripples_t__a3))),select((ripples_t__a18-30),select((ripples_t__a18-29),
      ((ripples_t__a7+ripples_t__a2)-ripples_t__a3),((ripples_t__a2-ripples_t__a7)-ripples_t__a3)),
      select((ripples_t__a18-31),((ripples_t__a7-ripples_t__a2)-ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a2)-ripples_t__a3)))))),
  select((ripples_t__a19-16),select((ripples_t__a19-8),select((ripples_t__a19-4),select((ripples_t__a19-2),
      select((ripples_t__a19-1),((ripples_t__a9+ripples_t__a3)+ripples_t__a17),
      ((ripples_t__a3-ripples_t__a9)+ripples_t__a17)),select((ripples_t__a19-3),
      ((ripples_t__a9-ripples_t__a3)+ripples_t__a17),(((-ripples_t__a9)-ripples_t__a3)+ripples_t__a17))),
      select((ripples_t__a19-6),select((ripples_t__a19-5),((ripples_t__a9+ripples_t__a3)-ripples_t__a17),
      ((ripples_t__a3-ripples_t__a9)-ripples_t__a17)),select((ripples_t__a19-7),
      ((ripples_t__a9-ripples_t__a3)-ripples_t__a17),(((-ripples_t__a9)-ripples_t__a3)-ripples_t__a17)))),
      select((ripples_t__a19-12),select((ripples_t__a19-10),select((ripples_t__a19-9),
      ((ripples_t__a5+ripples_t__a3)+ripples_t__a17),((ripples_t__a3-ripples_t__a5)+ripples_t__a17)),
      select((ripples_t__a19-11),((ripples_t__a5-ripples_t__a3)+ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a3)+ripples_t__a17))),select((ripples_t__a19-14),select((ripples_t__a19-13),
      ((ripples_t__a5+ripples_t__a3)-ripples_t__a17),((ripples_t__a3-ripples_t__a5)-ripples_t__a17)),
      select((ripples_t__a19-15),((ripples_t__a5-ripples_t__a3)-ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a3)-ripples_t__a17))))),select((ripples_t__a19-24),select((ripples_t__a19-20),
      select((ripples_t__a19-18),select((ripples_t__a19-17),((ripples_t__a5+ripples_t__a9)+ripples_t__a17),
      ((ripples_t__a9-ripples_t__a5)+ripples_t__a17)),select((ripples_t__a19-19),
      ((ripples_t__a5-ripples_t__a9)+ripples_t__a17),(((-ripples_t__a5)-ripples_t__a9)+ripples_t__a17))),
      select((ripples_t__a19-22),select((ripples_t__a19-21),((ripples_t__a5+ripples_t__a9)-ripples_t__a17),
      ((ripples_t__a9-ripples_t__a5)-ripples_t__a17)),select((ripples_t__a19-23),
      ((ripples_t__a5-ripples_t__a9)-ripples_t__a17),(((-ripples_t__a5)-ripples_t__a9)-ripples_t__a17)))),
      select((ripples_t__a19-28),select((ripples_t__a19-26),select((ripples_t__a19-25),
      ((ripples_t__a5+ripples_t__a9)+ripples_t__a3),((ripples_t__a9-ripples_t__a5)+ripples_t__a3)),
      select((ripples_t__a19-27),((ripples_t__a5-ripples_t__a9)+ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a9)+ripples_t__a3))),select((ripples_t__a19-30),select((ripples_t__a19-29),
      ((ripples_t__a5+ripples_t__a9)-ripples_t__a3),((ripples_t__a9-ripples_t__a5)-ripples_t__a3)),
      select((ripples_t__a19-31),((ripples_t__a5-ripples_t__a9)-ripples_t__a3),
      (((-ripples_t__a5)-ripples_t__a9)-ripples_t__a3)))))),
  select((ripples_t__a20-16),select((ripples_t__a20-8),select((ripples_t__a20-4),select((ripples_t__a20-2),
      select((ripples_t__a20-1),((ripples_t__a9+ripples_t__a3)+ripples_t__a17),
      ((ripples_t__a3-ripples_t__a9)+ripples_t__a17)),select((ripples_t__a20-3),
      ((ripples_t__a9-ripples_t__a3)+ripples_t__a17),(((-ripples_t__a9)-ripples_t__a3)+ripples_t__a17))),
      select((ripples_t__a20-6),select((ripples_t__a20-5),((ripples_t__a9+ripples_t__a3)-ripples_t__a17),
      ((ripples_t__a3-ripples_t__a9)-ripples_t__a17)),select((ripples_t__a20-7),
      ((ripples_t__a9-ripples_t__a3)-ripples_t__a17),(((-ripples_t__a9)-ripples_t__a3)-ripples_t__a17)))),
      select((ripples_t__a20-12),select((ripples_t__a20-10),select((ripples_t__a20-9),
      ((ripples_t__a7+ripples_t__a3)+ripples_t__a17),((ripples_t__a3-ripples_t__a7)+ripples_t__a17)),
      select((ripples_t__a20-11),((ripples_t__a7-ripples_t__a3)+ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a3)+ripples_t__a17))),select((ripples_t__a20-14),select((ripples_t__a20-13),
      ((ripples_t__a7+ripples_t__a3)-ripples_t__a17),((ripples_t__a3-ripples_t__a7)-ripples_t__a17)),
      select((ripples_t__a20-15),((ripples_t__a7-ripples_t__a3)-ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a3)-ripples_t__a17))))),select((ripples_t__a20-24),select((ripples_t__a20-20),
      select((ripples_t__a20-18),select((ripples_t__a20-17),((ripples_t__a7+ripples_t__a9)+ripples_t__a17),
      ((ripples_t__a9-ripples_t__a7)+ripples_t__a17)),select((ripples_t__a20-19),
      ((ripples_t__a7-ripples_t__a9)+ripples_t__a17),(((-ripples_t__a7)-ripples_t__a9)+ripples_t__a17))),
      select((ripples_t__a20-22),select((ripples_t__a20-21),((ripples_t__a7+ripples_t__a9)-ripples_t__a17),
      ((ripples_t__a9-ripples_t__a7)-ripples_t__a17)),select((ripples_t__a20-23),
      ((ripples_t__a7-ripples_t__a9)-ripples_t__a17),(((-ripples_t__a7)-ripples_t__a9)-ripples_t__a17)))),
      select((ripples_t__a20-28),select((ripples_t__a20-26),select((ripples_t__a20-25),
      ((ripples_t__a7+ripples_t__a9)+ripples_t__a3),((ripples_t__a9-ripples_t__a7)+ripples_t__a3)),
      select((ripples_t__a20-27),((ripples_t__a7-ripples_t__a9)+ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a9)+ripples_t__a3))),select((ripples_t__a20-30),select((ripples_t__a20-29),
      ((ripples_t__a7+ripples_t__a9)-ripples_t__a3),((ripples_t__a9-ripples_t__a7)-ripples_t__a3)),
      select((ripples_t__a20-31),((ripples_t__a7-ripples_t__a9)-ripples_t__a3),
      (((-ripples_t__a7)-ripples_t__a9)-ripples_t__a3)))))),
  select((ripples_t__a21-16),select((ripples_t__a21-8),select((ripples_t__a21-4),select((ripples_t__a21-2),
      select((ripples_t__a21-1),((ripples_t__a2+ripples_t__a12)+ripples_t__a17),
      ((ripples_t__a12-ripples_t__a2)+ripples_t__a17)),select((ripples_t__a21-3),
      ((ripples_t__a2-ripples_t__a12)+ripples_t__a17),(((-ripples_t__a2)-ripples_t__a12)+ripples_t__a17))),
      select((ripples_t__a21-6),select((ripples_t__a21-5),((ripples_t__a2+ripples_t__a12)-ripples_t__a17),
      ((ripples_t__a12-ripples_t__a2)-ripples_t__a17)),select((ripples_t__a21-7),
      ((ripples_t__a2-ripples_t__a12)-ripples_t__a17),(((-ripples_t__a2)-ripples_t__a12)-ripples_t__a17)))),
      select((ripples_t__a21-12),select((ripples_t__a21-10),select((ripples_t__a21-9),
      ((ripples_t__a5+ripples_t__a12)+ripples_t__a17),((ripples_t__a12-ripples_t__a5)+ripples_t__a17)),
      select((ripples_t__a21-11),((ripples_t__a5-ripples_t__a12)+ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a12)+ripples_t__a17))),select((ripples_t__a21-14),select((ripples_t__a21-13),
      ((ripples_t__a5+ripples_t__a12)-ripples_t__a17),((ripples_t__a12-ripples_t__a5)-ripples_t__a17)),
      select((ripples_t__a21-15),((ripples_t__a5-ripples_t__a12)-ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a12)-ripples_t__a17))))),select((ripples_t__a21-24),select((ripples_t__a21-20),
      select((ripples_t__a21-18),select((ripples_t__a21-17),((ripples_t__a5+ripples_t__a2)+ripples_t__a17),
      ((ripples_t__a2-ripples_t__a5)+ripples_t__a17)),select((ripples_t__a21-19),
      ((ripples_t__a5-ripples_t__a2)+ripples_t__a17),(((-ripples_t__a5)-ripples_t__a2)+ripples_t__a17))),
      select((ripples_t__a21-22),select((ripples_t__a21-21),((ripples_t__a5+ripples_t__a2)-ripples_t__a17),
      ((ripples_t__a2-ripples_t__a5)-ripples_t__a17)),select((ripples_t__a21-23),
      ((ripples_t__a5-ripples_t__a2)-ripples_t__a17),(((-ripples_t__a5)-ripples_t__a2)-ripples_t__a17)))),
      select((ripples_t__a21-28),select((ripples_t__a21-26),select((ripples_t__a21-25),
      ((ripples_t__a5+ripples_t__a2)+ripples_t__a12),((ripples_t__a2-ripples_t__a5)+ripples_t__a12)),
      select((ripples_t__a21-27),((ripples_t__a5-ripples_t__a2)+ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a2)+ripples_t__a12))),select((ripples_t__a21-30),select((ripples_t__a21-29),
      ((ripples_t__a5+ripples_t__a2)-ripples_t__a12),((ripples_t__a2-ripples_t__a5)-ripples_t__a12)),
      select((ripples_t__a21-31),((ripples_t__a5-ripples_t__a2)-ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a2)-ripples_t__a12)))))),
  select((ripples_t__a22-16),select((ripples_t__a22-8),select((ripples_t__a22-4),select((ripples_t__a22-2),
      select((ripples_t__a22-1),((ripples_t__a2+ripples_t__a12)+ripples_t__a17),
      ((ripples_t__a12-ripples_t__a2)+ripples_t__a17)),select((ripples_t__a22-3),
      ((ripples_t__a2-ripples_t__a12)+ripples_t__a17),(((-ripples_t__a2)-ripples_t__a12)+ripples_t__a17))),
      select((ripples_t__a22-6),select((ripples_t__a22-5),((ripples_t__a2+ripples_t__a12)-ripples_t__a17),
      ((ripples_t__a12-ripples_t__a2)-ripples_t__a17)),select((ripples_t__a22-7),
      ((ripples_t__a2-ripples_t__a12)-ripples_t__a17),(((-ripples_t__a2)-ripples_t__a12)-ripples_t__a17)))),
      select((ripples_t__a22-12),select((ripples_t__a22-10),select((ripples_t__a22-9),
      ((ripples_t__a7+ripples_t__a12)+ripples_t__a17),((ripples_t__a12-ripples_t__a7)+ripples_t__a17)),
      select((ripples_t__a22-11),((ripples_t__a7-ripples_t__a12)+ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a12)+ripples_t__a17))),select((ripples_t__a22-14),select((ripples_t__a22-13),
      ((ripples_t__a7+ripples_t__a12)-ripples_t__a17),((ripples_t__a12-ripples_t__a7)-ripples_t__a17)),
      select((ripples_t__a22-15),((ripples_t__a7-ripples_t__a12)-ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a12)-ripples_t__a17))))),select((ripples_t__a22-24),select((ripples_t__a22-20),
      select((ripples_t__a22-18),select((ripples_t__a22-17),((ripples_t__a7+ripples_t__a2)+ripples_t__a17),
      ((ripples_t__a2-ripples_t__a7)+ripples_t__a17)),select((ripples_t__a22-19),
      ((ripples_t__a7-ripples_t__a2)+ripples_t__a17),(((-ripples_t__a7)-ripples_t__a2)+ripples_t__a17))),
      select((ripples_t__a22-22),select((ripples_t__a22-21),((ripples_t__a7+ripples_t__a2)-ripples_t__a17),
      ((ripples_t__a2-ripples_t__a7)-ripples_t__a17)),select((ripples_t__a22-23),
      ((ripples_t__a7-ripples_t__a2)-ripples_t__a17),(((-ripples_t__a7)-ripples_t__a2)-ripples_t__a17)))),
      select((ripples_t__a22-28),select((ripples_t__a22-26),select((ripples_t__a22-25),
      ((ripples_t__a7+ripples_t__a2)+ripples_t__a12),((ripples_t__a2-ripples_t__a7)+ripples_t__a12)),
      select((ripples_t__a22-27),((ripples_t__a7-ripples_t__a2)+ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a2)+ripples_t__a12))),select((ripples_t__a22-30),select((ripples_t__a22-29),
      ((ripples_t__a7+ripples_t__a2)-ripples_t__a12),((ripples_t__a2-ripples_t__a7)-ripples_t__a12)),
      select((ripples_t__a22-31),((ripples_t__a7-ripples_t__a2)-ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a2)-ripples_t__a12)))))),
  select((ripples_t__a23-16),select((ripples_t__a23-8),select((ripples_t__a23-4),select((ripples_t__a23-2),
      select((ripples_t__a23-1),((ripples_t__a9+ripples_t__a12)+ripples_t__a17),
      ((ripples_t__a12-ripples_t__a9)+ripples_t__a17)),select((ripples_t__a23-3),
      ((ripples_t__a9-ripples_t__a12)+ripples_t__a17),(((-ripples_t__a9)-ripples_t__a12)+ripples_t__a17))),
      select((ripples_t__a23-6),select((ripples_t__a23-5),((ripples_t__a9+ripples_t__a12)-ripples_t__a17),
      ((ripples_t__a12-ripples_t__a9)-ripples_t__a17)),select((ripples_t__a23-7),
      ((ripples_t__a9-ripples_t__a12)-ripples_t__a17),(((-ripples_t__a9)-ripples_t__a12)-ripples_t__a17)))),
      select((ripples_t__a23-12),select((ripples_t__a23-10),select((ripples_t__a23-9),
      ((ripples_t__a5+ripples_t__a12)+ripples_t__a17),((ripples_t__a12-ripples_t__a5)+ripples_t__a17)),
      select((ripples_t__a23-11),((ripples_t__a5-ripples_t__a12)+ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a12)+ripples_t__a17))),select((ripples_t__a23-14),select((ripples_t__a23-13),
      ((ripples_t__a5+ripples_t__a12)-ripples_t__a17),((ripples_t__a12-ripples_t__a5)-ripples_t__a17)),
      select((ripples_t__a23-15),((ripples_t__a5-ripples_t__a12)-ripples_t__a17),
      (((-ripples_t__a5)-ripples_t__a12)-ripples_t__a17))))),select((ripples_t__a23-24),select((ripples_t__a23-20),
      select((ripples_t__a23-18),select((ripples_t__a23-17),((ripples_t__a5+ripples_t__a9)+ripples_t__a17),
      ((ripples_t__a9-ripples_t__a5)+ripples_t__a17)),select((ripples_t__a23-19),
      ((ripples_t__a5-ripples_t__a9)+ripples_t__a17),(((-ripples_t__a5)-ripples_t__a9)+ripples_t__a17))),
      select((ripples_t__a23-22),select((ripples_t__a23-21),((ripples_t__a5+ripples_t__a9)-ripples_t__a17),
      ((ripples_t__a9-ripples_t__a5)-ripples_t__a17)),select((ripples_t__a23-23),
      ((ripples_t__a5-ripples_t__a9)-ripples_t__a17),(((-ripples_t__a5)-ripples_t__a9)-ripples_t__a17)))),
      select((ripples_t__a23-28),select((ripples_t__a23-26),select((ripples_t__a23-25),
      ((ripples_t__a5+ripples_t__a9)+ripples_t__a12),((ripples_t__a9-ripples_t__a5)+ripples_t__a12)),
      select((ripples_t__a23-27),((ripples_t__a5-ripples_t__a9)+ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a9)+ripples_t__a12))),select((ripples_t__a23-30),select((ripples_t__a23-29),
      ((ripples_t__a5+ripples_t__a9)-ripples_t__a12),((ripples_t__a9-ripples_t__a5)-ripples_t__a12)),
      select((ripples_t__a23-31),((ripples_t__a5-ripples_t__a9)-ripples_t__a12),
      (((-ripples_t__a5)-ripples_t__a9)-ripples_t__a12)))))),
  select((ripples_t__a24-16),select((ripples_t__a24-8),select((ripples_t__a24-4),select((ripples_t__a24-2),
      select((ripples_t__a24-1),((ripples_t__a9+ripples_t__a12)+ripples_t__a17),
      ((ripples_t__a12-ripples_t__a9)+ripples_t__a17)),select((ripples_t__a24-3),
      ((ripples_t__a9-ripples_t__a12)+ripples_t__a17),(((-ripples_t__a9)-ripples_t__a12)+ripples_t__a17))),
      select((ripples_t__a24-6),select((ripples_t__a24-5),((ripples_t__a9+ripples_t__a12)-ripples_t__a17),
      ((ripples_t__a12-ripples_t__a9)-ripples_t__a17)),select((ripples_t__a24-7),
      ((ripples_t__a9-ripples_t__a12)-ripples_t__a17),(((-ripples_t__a9)-ripples_t__a12)-ripples_t__a17)))),
      select((ripples_t__a24-12),select((ripples_t__a24-10),select((ripples_t__a24-9),
      ((ripples_t__a7+ripples_t__a12)+ripples_t__a17),((ripples_t__a12-ripples_t__a7)+ripples_t__a17)),
      select((ripples_t__a24-11),((ripples_t__a7-ripples_t__a12)+ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a12)+ripples_t__a17))),select((ripples_t__a24-14),select((ripples_t__a24-13),
      ((ripples_t__a7+ripples_t__a12)-ripples_t__a17),((ripples_t__a12-ripples_t__a7)-ripples_t__a17)),
      select((ripples_t__a24-15),((ripples_t__a7-ripples_t__a12)-ripples_t__a17),
      (((-ripples_t__a7)-ripples_t__a12)-ripples_t__a17))))),select((ripples_t__a24-24),select((ripples_t__a24-20),
      select((ripples_t__a24-18),select((ripples_t__a24-17),((ripples_t__a7+ripples_t__a9)+ripples_t__a17),
      ((ripples_t__a9-ripples_t__a7)+ripples_t__a17)),select((ripples_t__a24-19),
      ((ripples_t__a7-ripples_t__a9)+ripples_t__a17),(((-ripples_t__a7)-ripples_t__a9)+ripples_t__a17))),
      select((ripples_t__a24-22),select((ripples_t__a24-21),((ripples_t__a7+ripples_t__a9)-ripples_t__a17),
      ((ripples_t__a9-ripples_t__a7)-ripples_t__a17)),select((ripples_t__a24-23),
      ((ripples_t__a7-ripples_t__a9)-ripples_t__a17),(((-ripples_t__a7)-ripples_t__a9)-ripples_t__a17)))),
      select((ripples_t__a24-28),select((ripples_t__a24-26),select((ripples_t__a24-25),
      ((ripples_t__a7+ripples_t__a9)+ripples_t__a12),((ripples_t__a9-ripples_t__a7)+ripples_t__a12)),
      select((ripples_t__a24-27),((ripples_t__a7-ripples_t__a9)+ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a9)+ripples_t__a12))),select((ripples_t__a24-30),select((ripples_t__a24-29),
      ((ripples_t__a7+ripples_t__a9)-ripples_t__a12),((ripples_t__a9-ripples_t__a7)-ripples_t__a12)),
      select((ripples_t__a24-31),((ripples_t__a7-ripples_t__a9)-ripples_t__a12),
      (((-ripples_t__a7)-ripples_t__a9)-ripples_t__a12)))))))
}
#declare ripples_t__c68 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9, ripples_t__a10, ripples_t__a11, ripples_t__a12,
    ripples_t__a13, ripples_t__a14) {
  ripples_t__c69(mod(mod(((((ripples_t__a1+ripples_t__a2)*34)+10)*(ripples_t__a1+ripples_t__a2)),289),32),
  ripples_t__a3,
  ripples_t__a4,
  ripples_t__a5,
  ripples_t__a6,
  mod(mod(((((ripples_t__a7+ripples_t__a2)*34)+10)*(ripples_t__a7+ripples_t__a2)),289),32),
  (ripples_t__a6-1),
  mod(mod(((((ripples_t__a8+ripples_t__a2)*34)+10)*(ripples_t__a8+ripples_t__a2)),289),32),
  (ripples_t__a3-1),
  mod(mod(((((ripples_t__a9+ripples_t__a2)*34)+10)*(ripples_t__a9+ripples_t__a2)),289),32),
  mod(mod(((((ripples_t__a10+ripples_t__a2)*34)+10)*(ripples_t__a10+ripples_t__a2)),289),32),
  (ripples_t__a4-1),
  mod(mod(((((ripples_t__a11+ripples_t__a2)*34)+10)*(ripples_t__a11+ripples_t__a2)),289),32),
  mod(mod(((((ripples_t__a12+ripples_t__a2)*34)+10)*(ripples_t__a12+ripples_t__a2)),289),32),
  mod(mod(((((ripples_t__a13+ripples_t__a2)*34)+10)*(ripples_t__a13+ripples_t__a2)),289),32),
  mod(mod(((((ripples_t__a1+ripples_t__a14)*34)+10)*(ripples_t__a1+ripples_t__a14)),289),32),
  (ripples_t__a5-1),
  mod(mod(((((ripples_t__a7+ripples_t__a14)*34)+10)*(ripples_t__a7+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a8+ripples_t__a14)*34)+10)*(ripples_t__a8+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a9+ripples_t__a14)*34)+10)*(ripples_t__a9+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a10+ripples_t__a14)*34)+10)*(ripples_t__a10+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a11+ripples_t__a14)*34)+10)*(ripples_t__a11+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a12+ripples_t__a14)*34)+10)*(ripples_t__a12+ripples_t__a14)),289),32),
  mod(mod(((((ripples_t__a13+ripples_t__a14)*34)+10)*(ripples_t__a13+ripples_t__a14)),289),32))
}
#declare ripples_t__c67 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9, ripples_t__a10) {
  ripples_t__c68(mod((((ripples_t__a1*34)+10)*ripples_t__a1),289),
  ripples_t__a3,
  ripples_t__a4,
  ripples_t__a5,
  ripples_t__a6,
  ripples_t__a7,
  mod((((ripples_t__a8*34)+10)*ripples_t__a8),289),
  mod((((ripples_t__a9*34)+10)*ripples_t__a9),289),
  mod((((ripples_t__a10*34)+10)*ripples_t__a10),289),
  mod((((ripples_t__a1*34)+44)*(ripples_t__a1+1)),289),
  mod((((ripples_t__a8*34)+44)*(ripples_t__a8+1)),289),
  mod((((ripples_t__a9*34)+44)*(ripples_t__a9+1)),289),
  mod((((ripples_t__a10*34)+44)*(ripples_t__a10+1)),289),
  select(((ripples_t__a3+1)-(ripples_t__a2-0.5)),(ripples_t__a3+1),0))
}
#declare ripples_t__c66 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9) {
  ripples_t__c67((mod((((ripples_t__a1*34)+10)*ripples_t__a1),289)+ripples_t__a2),
  ripples_t__a3,
  ripples_t__a4,
  ripples_t__a5,
  ripples_t__a6,
  ripples_t__a7,
  ripples_t__a8,
  (mod((((ripples_t__a9*34)+10)*ripples_t__a9),289)+ripples_t__a2),
  (mod((((ripples_t__a1*34)+44)*(ripples_t__a1+1)),289)+ripples_t__a2),
  (mod((((ripples_t__a9*34)+44)*(ripples_t__a9+1)),289)+ripples_t__a2))
}
#declare ripples_t__c65 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7, ripples_t__a8, ripples_t__a9) {
  ripples_t__c66((mod((((ripples_t__a1*34)+10)*ripples_t__a1),289)+ripples_t__a2),
  ripples_t__a3,
  ripples_t__a4,
  ripples_t__a5,
  ripples_t__a6,
  ripples_t__a7,
  ripples_t__a8,
  ripples_t__a9,
  (mod((((ripples_t__a1*34)+44)*(ripples_t__a1+1)),289)+ripples_t__a2))
}
#declare ripples_t__sn0 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3, ripples_t__a4, ripples_t__a5,
    ripples_t__a6, ripples_t__a7) {
  ripples_t__c65(mod((floor(ripples_t__a1)+ripples_t__a5),289),
  mod((floor(ripples_t__a2)+ripples_t__a5),289),
  mod((floor(ripples_t__a3)+ripples_t__a5),289),
  ripples_t__a6,
  mod((mod((floor(ripples_t__a4)+ripples_t__a7),ripples_t__a6)+ripples_t__a6),ripples_t__a6),
  (ripples_t__a2-floor(ripples_t__a2)),
  (ripples_t__a3-floor(ripples_t__a3)),
  (ripples_t__a4-floor(ripples_t__a4)),
  (ripples_t__a1-floor(ripples_t__a1)))
}
// the texture at time ripples_t__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro ripples_t__at(ripples_t__t, ripples_t__k)
#local ripples_t__u74 = (2*ripples_t__t);
#local ripples_t__u75 = (3*ripples_t__t);
#local ripples_t__u76 = (ripples_t__u75*2);
// texture value
#local ripples_t__c77 = function(ripples_t__a1, ripples_t__a2, ripples_t__a3) {
  pow(min(max(min(max((((abs(ripples_t__sn0(ripples_t__a1,ripples_t__a2,ripples_t__a3,ripples_t__u75,0,3,
      0))+(abs(ripples_t__sn0((ripples_t__a1*2),(ripples_t__a2*2),(ripples_t__a3*2),ripples_t__u76,1,3,
      1))*0.5))*1.3)/max(0.6,0.6)),0),1),0),1),max(0.35,0.35))
}
#local ripples_t__value = function(x, y, z) {
  ripples_t__c77(((x+(((((ripples_t__sn0((x*1.5),(y*1.5),(z*1.5),ripples_t__u74,0,2,0)*0.5)+0.5)*2)-1)*0.08))*3),
  ((y+(((((ripples_t__sn0((x*1.5),(y*1.5),(z*1.5),ripples_t__u74,101,2,1)*0.5)+0.5)*2)-1)*0.08))*3),
  (((z+(((((ripples_t__sn0((x*1.5),(y*1.5),(z*1.5),ripples_t__u74,203,2,1)*0.5)+0.5)*2)-1)*0.08))*3)+0.37))
}
// colour channel
#local ripples_t__c80 = function(ripples_t__a1, ripples_t__a2) {
  select((ripples_t__a2-1),
      (((((((ripples_t__a1-ripples_t__a2)*0.4600000000000002)+(-0.7600000000000001))*(ripples_t__a1-ripples_t__a2))+(
      -0.30000000000000004))*(ripples_t__a1-ripples_t__a2))+0.9),
      (((((((ripples_t__a1-ripples_t__a2)*(-0.020000000000000052))+0.18000000000000002)*(ripples_t__a1-ripples_t__a2))+(
      -0.44))*(ripples_t__a1-ripples_t__a2))+0.3))
}
#local ripples_t__c79 = function(ripples_t__a1) {
  ripples_t__c80(ripples_t__a1,
  min(floor(ripples_t__a1),1))
}
#local ripples_t__c78 = function(ripples_t__a1) {
  ripples_t__c79((min(max(ripples_t__a1,0),1)*2))
}
#local ripples_t__r = function(x, y, z) {
  ripples_t__c78(ripples_t__value(x,y,z))
}
// colour channel
#local ripples_t__c83 = function(ripples_t__a1, ripples_t__a2) {
  select((ripples_t__a2-1),
      (((((((ripples_t__a1-ripples_t__a2)*0.07500000000000018)+(-0.2250000000000001))*(ripples_t__a1-ripples_t__a2))+(
      -0.15000000000000002))*(ripples_t__a1-ripples_t__a2))+1),
      (((((((ripples_t__a1-ripples_t__a2)*0.2999999999999998)+(-0.375))*(ripples_t__a1-ripples_t__a2))+(-0.375))*(
      ripples_t__a1-ripples_t__a2))+0.7))
}
#local ripples_t__c82 = function(ripples_t__a1) {
  ripples_t__c83(ripples_t__a1,
  min(floor(ripples_t__a1),1))
}
#local ripples_t__c81 = function(ripples_t__a1) {
  ripples_t__c82((min(max(ripples_t__a1,0),1)*2))
}
#local ripples_t__g = function(x, y, z) {
  ripples_t__c81(ripples_t__value(x,y,z))
}
// colour channel
#local ripples_t__c86 = function(ripples_t__a1, ripples_t__a2) {
  select((ripples_t__a2-1),
      (((((((ripples_t__a1-ripples_t__a2)*(-0.049999999999999906))+(-0.02500000000000005))*(
      ripples_t__a1-ripples_t__a2))+(-0.07500000000000001))*(ripples_t__a1-ripples_t__a2))+1),
      (((((((ripples_t__a1-ripples_t__a2)*0.32499999999999984)+(-0.44999999999999996))*(ripples_t__a1-ripples_t__a2))+(
      -0.275))*(ripples_t__a1-ripples_t__a2))+0.85))
}
#local ripples_t__c85 = function(ripples_t__a1) {
  ripples_t__c86(ripples_t__a1,
  min(floor(ripples_t__a1),1))
}
#local ripples_t__c84 = function(ripples_t__a1) {
  ripples_t__c85((min(max(ripples_t__a1,0),1)*2))
}
#local ripples_t__b = function(x, y, z) {
  ripples_t__c84(ripples_t__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (ripples_t__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, ripples_t__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ripples_t__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ripples_t__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, ripples_t__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, ripples_t__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, ripples_t__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, ripples_t__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, ripples_t__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, ripples_t__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, ripples_t__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, ripples_t__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (ripples_t__fn) #undef ripples_t__fn #end
  #declare ripples_t__fn = function(x, y, z) { ripples_t__value(x, y, z) }
#break
#case (5)
  #ifdef (ripples_t__fn) #undef ripples_t__fn #end
  #declare ripples_t__fn = function(x, y, z) { ripples_t__r(x, y, z) }
#break
#case (6)
  #ifdef (ripples_t__fn) #undef ripples_t__fn #end
  #declare ripples_t__fn = function(x, y, z) { ripples_t__g(x, y, z) }
#break
#case (7)
  #ifdef (ripples_t__fn) #undef ripples_t__fn #end
  #declare ripples_t__fn = function(x, y, z) { ripples_t__b(x, y, z) }
#break
#case (8)
  #declare ripples_t_value = function(x, y, z) { ripples_t__value(x, y, z) }
  #declare ripples_t_r = function(x, y, z) { ripples_t__r(x, y, z) }
  #declare ripples_t_g = function(x, y, z) { ripples_t__g(x, y, z) }
  #declare ripples_t_b = function(x, y, z) { ripples_t__b(x, y, z) }
#break
#end
#end
#macro ripples_t_pigment(ripples_t__t) ripples_t__at(ripples_t__t, 0) #end
#macro ripples_t_normal(ripples_t__t) ripples_t__at(ripples_t__t, 1) #end
#macro ripples_t_transmit(ripples_t__t) ripples_t__at(ripples_t__t, 2) #end
#macro ripples_t_density(ripples_t__t) ripples_t__at(ripples_t__t, 3) #end
#macro ripples_t_function(ripples_t__t, ripples_t__c)
  #if (ripples_t__c < 0 | ripples_t__c > 3 | ripples_t__c != int(ripples_t__c))
    #error "ripples_t_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  ripples_t__at(ripples_t__t, 4 + ripples_t__c)
  function(x, y, z) { ripples_t__fn(x, y, z) }
#end
// the functions at the time the file is included
#ifdef (ntime) ripples_t__at(ntime, 8) #else ripples_t__at(0, 8) #end
#end
