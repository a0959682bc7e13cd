// texanim: a texture for POV-Ray 3.7 (exact noise)
// Colours are linear: use global_settings { assumed_gamma 1.0 }.
// The scene shows it over x in [-1, 1], y in [-1, 1] at z = 0, in the
// object's coordinates (scale or translate the texture to fit it).
// Public identifiers (all others begin with whirlpool__). T is the animation's
// time ntime, 0 to 1; the macros read it when they are called.
//   whirlpool_pigment(T): macro, the colour as a pigment:
//       pigment { whirlpool_pigment(0.5) }
//   whirlpool_transmit(T): macro, the colour with transmit 1 - value, to lay it
//       over other objects (fire): pigment { whirlpool_transmit(0.5) }
//   whirlpool_normal(T): macro, the value as bumps:
//       normal { whirlpool_normal(0.5) 0.5 }
//   whirlpool_density(T): macro, the colour as a media density:
//       interior { media { emission 1 density { whirlpool_density(0.5) } } }
//       in a hollow object with pigment { rgbt 1 }
//   whirlpool_function(T, C): macro, a function(x, y, z) of the value (C = 0) or
//       of the red, green or blue channel (C = 1, 2, 3), unclamped:
//       #declare F = whirlpool_function(0.5, 0);
//   whirlpool_value(x, y, z), whirlpool_r(x, y, z),
//   whirlpool_g(x, y, z), whirlpool_b(x, y, z): those functions at the time when the
//       file is included: ntime if declared by then, else 0 (the
//       only names for which that order matters)
//   whirlpool__inc: declared by the file, which may be included more than once
// (Earlier includes declared whirlpool_pigment and whirlpool_normal as objects at the
// ntime when the file was included; write whirlpool_pigment(ntime) for those now.)
// Media: density { whirlpool_pigment(T) } fails (a density is not a pigment); use
// whirlpool_density(T) or the value under a colour map of one's own:
//   #declare F = whirlpool_function(0.5, 0);
//   ... density { function { max(0, min(1, F(x, y, z))) }
//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }
#ifndef (whirlpool__inc)
#declare whirlpool__inc = 1;
// signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289
#declare whirlpool__c71 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3) {
  ((whirlpool__a1+(whirlpool__a2*(whirlpool__a3-whirlpool__a1)))*0.96)
}
#declare whirlpool__c70 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6) {
  whirlpool__c71((whirlpool__a2+(whirlpool__a3*(whirlpool__a4-whirlpool__a2))),
  (((whirlpool__a1*whirlpool__a1)*whirlpool__a1)*((whirlpool__a1*((whirlpool__a1*6)-15))+10)),
  (whirlpool__a5+(whirlpool__a3*(whirlpool__a6-whirlpool__a5))))
}
#declare whirlpool__c69 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6, whirlpool__a7, whirlpool__a8, whirlpool__a9, whirlpool__a10, whirlpool__a11) {
  whirlpool__c70(whirlpool__a2,
  (whirlpool__a3+(whirlpool__a4*(whirlpool__a5-whirlpool__a3))),
  (((whirlpool__a1*whirlpool__a1)*whirlpool__a1)*((whirlpool__a1*((whirlpool__a1*6)-15))+10)),
  (whirlpool__a6+(whirlpool__a4*(whirlpool__a7-whirlpool__a6))),
  (whirlpool__a8+(whirlpool__a4*(whirlpool__a9-whirlpool__a8))),
  (whirlpool__a10+(whirlpool__a4*(whirlpool__a11-whirlpool__a10))))
}
#declare whirlpool__c68 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6, whirlpool__a7, whirlpool__a8, whirlpool__a9, whirlpool__a10, whirlpool__a11, whirlpool__a12,
    whirlpool__a13, whirlpool__a14) {
  whirlpool__c69(whirlpool__a3,
  whirlpool__a4,
  select((whirlpool__a1-8),select((whirlpool__a1-4),select((whirlpool__a1-2),select((whirlpool__a1-1),
      (whirlpool__a2+whirlpool__a3),(whirlpool__a3-whirlpool__a2)),select((whirlpool__a1-3),
      (whirlpool__a2-whirlpool__a3),((-whirlpool__a2)-whirlpool__a3))),select((whirlpool__a1-6),
      select((whirlpool__a1-5),(whirlpool__a2+whirlpool__a4),(whirlpool__a4-whirlpool__a2)),select((whirlpool__a1-7),
      (whirlpool__a2-whirlpool__a4),((-whirlpool__a2)-whirlpool__a4)))),select((whirlpool__a1-12),
      select((whirlpool__a1-10),select((whirlpool__a1-9),(whirlpool__a3+whirlpool__a4),(whirlpool__a4-whirlpool__a3)),
      select((whirlpool__a1-11),(whirlpool__a3-whirlpool__a4),((-whirlpool__a3)-whirlpool__a4))),
      select((whirlpool__a1-14),select((whirlpool__a1-13),(whirlpool__a2+whirlpool__a3),(whirlpool__a4-whirlpool__a3)),
      select((whirlpool__a1-15),(whirlpool__a3-whirlpool__a2),((-whirlpool__a3)-whirlpool__a4))))),
  (((whirlpool__a2*whirlpool__a2)*whirlpool__a2)*((whirlpool__a2*((whirlpool__a2*6)-15))+10)),
  select((whirlpool__a5-8),select((whirlpool__a5-4),select((whirlpool__a5-2),select((whirlpool__a5-1),
      (whirlpool__a6+whirlpool__a3),(whirlpool__a3-whirlpool__a6)),select((whirlpool__a5-3),
      (whirlpool__a6-whirlpool__a3),((-whirlpool__a6)-whirlpool__a3))),select((whirlpool__a5-6),
      select((whirlpool__a5-5),(whirlpool__a6+whirlpool__a4),(whirlpool__a4-whirlpool__a6)),select((whirlpool__a5-7),
      (whirlpool__a6-whirlpool__a4),((-whirlpool__a6)-whirlpool__a4)))),select((whirlpool__a5-12),
      select((whirlpool__a5-10),select((whirlpool__a5-9),(whirlpool__a3+whirlpool__a4),(whirlpool__a4-whirlpool__a3)),
      select((whirlpool__a5-11),(whirlpool__a3-whirlpool__a4),((-whirlpool__a3)-whirlpool__a4))),
      select((whirlpool__a5-14),select((whirlpool__a5-13),(whirlpool__a6+whirlpool__a3),(whirlpool__a4-whirlpool__a3)),
      select((whirlpool__a5-15),(whirlpool__a3-whirlpool__a6),((-whirlpool__a3)-whirlpool__a4))))),
  select((whirlpool__a7-8),select((whirlpool__a7-4),select((whirlpool__a7-2),select((whirlpool__a7-1),
      (whirlpool__a2+whirlpool__a8),(whirlpool__a8-whirlpool__a2)),select((whirlpool__a7-3),
      (whirlpool__a2-whirlpool__a8),((-whirlpool__a2)-whirlpool__a8))),select((whirlpool__a7-6),
      select((whirlpool__a7-5),(whirlpool__a2+whirlpool__a4),(whirlpool__a4-whirlpool__a2)),select((whirlpool__a7-7),
      (whirlpool__a2-whirlpool__a4),((-whirlpool__a2)-whirlpool__a4)))),select((whirlpool__a7-12),
      select((whirlpool__a7-10),select((whirlpool__a7-9),(whirlpool__a8+whirlpool__a4),(whirlpool__a4-whirlpool__a8)),
      select((whirlpool__a7-11),(whirlpool__a8-whirlpool__a4),((-whirlpool__a8)-whirlpool__a4))),
      select((whirlpool__a7-14),select((whirlpool__a7-13),(whirlpool__a2+whirlpool__a8),(whirlpool__a4-whirlpool__a8)),
      select((whirlpool__a7-15),(whirlpool__a8-whirlpool__a2),((-whirlpool__a8)-whirlpool__a4))))),
  select((whirlpool__a9-8),select((whirlpool__a9-4),select((whirlpool__a9-2),select((whirlpool__a9-1),
      (whirlpool__a6+whirlpool__a8),(whirlpool__a8-whirlpool__a6)),select((whirlpool__a9-3),
      (whirlpool__a6-whirlpool__a8),((-whirlpool__a6)-whirlpool__a8))),select((whirlpool__a9-6),
      select((whirlpool__a9-5),(whirlpool__a6+whirlpool__a4),(whirlpool__a4-whirlpool__a6)),select((whirlpool__a9-7),
      (whirlpool__a6-whirlpool__a4),((-whirlpool__a6)-whirlpool__a4)))),select((whirlpool__a9-12),
      select((whirlpool__a9-10),select((whirlpool__a9-9),(whirlpool__a8+whirlpool__a4),(whirlpool__a4-whirlpool__a8)),
      select((whirlpool__a9-11),(whirlpool__a8-whirlpool__a4),((-whirlpool__a8)-whirlpool__a4))),
      select((whirlpool__a9-14),select((whirlpool__a9-13),(whirlpool__a6+whirlpool__a8),(whirlpool__a4-whirlpool__a8)),
      select((whirlpool__a9-15),(whirlpool__a8-whirlpool__a6),((-whirlpool__a8)-whirlpool__a4))))),
  select((whirlpool__a10-8),select((whirlpool__a10-4),select((whirlpool__a10-2),select((whirlpool__a10-1),
      (whirlpool__a2+whirlpool__a3),(whirlpool__a3-whirlpool__a2)),select((whirlpool__a10-3),
      (whirlpool__a2-whirlpool__a3),((-whirlpool__a2)-whirlpool__a3))),select((whirlpool__a10-6),
      select((whirlpool__a10-5),(whirlpool__a2+whirlpool__a11),(whirlpool__a11-whirlpool__a2)),
      select((whirlpool__a10-7),(whirlpool__a2-whirlpool__a11),((-whirlpool__a2)-whirlpool__a11)))),
      select((whirlpool__a10-12),select((whirlpool__a10-10),select((whirlpool__a10-9),(whirlpool__a3+whirlpool__a11),
      (whirlpool__a11-whirlpool__a3)),select((whirlpool__a10-11),(whirlpool__a3-whirlpool__a11),
      ((-whirlpool__a3)-whirlpool__a11))),select((whirlpool__a10-14),select((whirlpool__a10-13),
      (whirlpool__a2+whirlpool__a3),(whirlpool__a11-whirlpool__a3)),select((whirlpool__a10-15),
      (whirlpool__a3-whirlpool__a2),((-whirlpool__a3)-whirlpool__a11))))),
  select((whirlpool__a12-8),select((whirlpool__a12-4),select((whirlpool__a12-2),select((whirlpool__a12-1),
      (whirlpool__a6+whirlpool__a3),(whirlpool__a3-whirlpool__a6)),select((whirlpool__a12-3),
      (whirlpool__a6-whirlpool__a3),((-whirlpool__a6)-whirlpool__a3))),select((whirlpool__a12-6),
      select((whirlpool__a12-5),(whirlpool__a6+whirlpool__a11),(whirlpool__a11-whirlpool__a6)),
      select((whirlpool__a12-7),(whirlpool__a6-whirlpool__a11),((-whirlpool__a6)-whirlpool__a11)))),
      select((whirlpool__a12-12),select((whirlpool__a12-10),select((whirlpool__a12-9),(whirlpool__a3+whirlpool__a11),
      (whirlpool__a11-whirlpool__a3)),select((whirlpool__a12-11),(whirlpool__a3-whirlpool__a11),
      ((-whirlpool__a3)-whirlpool__a11))),select((whirlpool__a12-14),select((whirlpool__a12-13),
      (whirlpool__a6+whirlpool__a3),(whirlpool__a11-whirlpool__a3)),select((whirlpool__a12-15),
      (whirlpool__a3-whirlpool__a6),((-whirlpool__a3)-whirlpool__a11))))),
  select((whirlpool__a13-8),select((whirlpool__a13-4),select((whirlpool__a13-2),select((whirlpool__a13-1),
      (whirlpool__a2+whirlpool__a8),(whirlpool__a8-whirlpool__a2)),select((whirlpool__a13-3),
      (whirlpool__a2-whirlpool__a8),((-whirlpool__a2)-whirlpool__a8))),select((whirlpool__a13-6),
      select((whirlpool__a13-5),(whirlpool__a2+whirlpool__a11),(whirlpool__a11-whirlpool__a2)),
      select((whirlpool__a13-7),(whirlpool__a2-whirlpool__a11),((-whirlpool__a2)-whirlpool__a11)))),
      select((whirlpool__a13-12),select((whirlpool__a13-10),select((whirlpool__a13-9),(whirlpool__a8+whirlpool__a11),
      (whirlpool__a11-whirlpool__a8)),select((whirlpool__a13-11),(whirlpool__a8-whirlpool__a11),
      ((-whirlpool__a8)-whirlpool__a11))),select((whirlpool__a13-14),select((whirlpool__a13-13),
      (whirlpool__a2+whirlpool__a8),(whirlpool__a11-whirlpool__a8)),select((whirlpool__a13-15),
      (whirlpool__a8-whirlpool__a2),((-whirlpool__a8)-whirlpool__a11))))),
  select((whirlpool__a14-8),select((whirlpool__a14-4),select((whirlpool__a14-2),select((whirlpool__a14-1),
      (whirlpool__a6+whirlpool__a8),(whirlpool__a8-whirlpool__a6)),select((whirlpool__a14-3),
      (whirlpool__a6-whirlpool__a8),((-whirlpool__a6)-whirlpool__a8))),select((whirlpool__a14-6),
      select((whirlpool__a14-5),(whirlpool__a6+whirlpool__a11),(whirlpool__a11-whirlpool__a6)),
      select((whirlpool__a14-7),(whirlpool__a6-whirlpool__a11),((-whirlpool__a6)-whirlpool__a11)))),
      select((whirlpool__a14-12),select((whirlpool__a14-10),select((whirlpool__a14-9),(whirlpool__a8+whirlpool__a11),
      (whirlpool__a11-whirlpool__a8)),select((whirlpool__a14-11),(whirlpool__a8-whirlpool__a11),
      ((-whirlpool__a8)-whirlpool__a11))),select((whirlpool__a14-14),select((whirlpool__a14-13),
      (whirlpool__a6+whirlpool__a8),(whirlpool__a11-whirlpool__a8)),select((whirlpool__a14-15),
      (whirlpool__a8-whirlpool__a6),((-whirlpool__a8)-whirlpool__a11))))))
}
#declare whirlpool__c67 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6, whirlpool__a7) {
  whirlpool__c68(mod(mod((((whirlpool__a1*34)+10)*whirlpool__a1),289),16),
  whirlpool__a2,
  whirlpool__a3,
  whirlpool__a4,
  mod(mod((((whirlpool__a5*34)+10)*whirlpool__a5),289),16),
  (whirlpool__a2-1),
  mod(mod((((whirlpool__a6*34)+10)*whirlpool__a6),289),16),
  (whirlpool__a3-1),
  mod(mod((((whirlpool__a7*34)+10)*whirlpool__a7),289),16),
  mod(mod((((whirlpool__a1*34)+44)*(whirlpool__a1+1)),289),16),
  (whirlpool__a4-1),
  mod(mod((((whirlpool__a5*34)+44)*(whirlpool__a5+1)),289),16),
  mod(mod((((whirlpool__a6*34)+44)*(whirlpool__a6+1)),289),16),
  mod(mod((((whirlpool__a7*34)+44)*(whirlpool__a7+1)),289),16))
}
#declare whirlpool__c66 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6) {
  whirlpool__c67((mod((((whirlpool__a1*34)+10)*whirlpool__a1),289)+whirlpool__a2),
  whirlpool__a3,
  whirlpool__a4,
  whirlpool__a5,
  (mod((((whirlpool__a6*34)+10)*whirlpool__a6),289)+whirlpool__a2),
  (mod((((whirlpool__a1*34)+44)*(whirlpool__a1+1)),289)+whirlpool__a2),
  (mod((((whirlpool__a6*34)+44)*(whirlpool__a6+1)),289)+whirlpool__a2))
}
#declare whirlpool__c65 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6) {
  whirlpool__c66((mod((((whirlpool__a1*34)+10)*whirlpool__a1),289)+whirlpool__a2),
  whirlpool__a3,
  whirlpool__a4,
  whirlpool__a5,
  whirlpool__a6,
  (mod((((whirlpool__a1*34)+44)*(whirlpool__a1+1)),289)+whirlpool__a2))
}
#declare whirlpool__sn0 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4) {
  whirlpool__c65(mod((floor(whirlpool__a1)+whirlpool__a4),289),
  mod((floor(whirlpool__a2)+whirlpool__a4),289),
  mod((floor(whirlpool__a3)+whirlpool__a4),289),
  (whirlpool__a1-floor(whirlpool__a1)),
  (whirlpool__a2-floor(whirlpool__a2)),
  (whirlpool__a3-floor(whirlpool__a3)))
}
// the texture at time whirlpool__t, K: 0 pigment, 1 normal, 2 transmit, 3 density,
// 4..7 the value's and the channels' functions, 8 the file's own functions
#macro whirlpool__at(whirlpool__t, whirlpool__k)
#local whirlpool__u72 = (0.3*whirlpool__t);
#local whirlpool__u73 = (9.42477796076938*whirlpool__t);
// texture value
#local whirlpool__c76 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3) {
  ((sin(min(max(((whirlpool__a1+((((abs(whirlpool__sn0((whirlpool__a1*2),whirlpool__a2,whirlpool__a3,
      0))+(abs(whirlpool__sn0(((whirlpool__a1*2)*2),(whirlpool__a2*2),(whirlpool__a3*2),
      1))*0.5))+(abs(whirlpool__sn0(((whirlpool__a1*2)*4),(whirlpool__a2*4),(whirlpool__a3*4),
      2))*0.25))+(abs(whirlpool__sn0(((whirlpool__a1*2)*8),(whirlpool__a2*8),(whirlpool__a3*8),3))*0.125))*0.8))*6),
      (-1e+15)),1e+15))*0.5)+0.5)
}
#local whirlpool__c75 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4, whirlpool__a5,
    whirlpool__a6) {
  whirlpool__c76((whirlpool__a1+((whirlpool__a3*((whirlpool__a1*whirlpool__a4)+(
      whirlpool__a2*whirlpool__a5)))-whirlpool__a1)),
  ((whirlpool__a2+((whirlpool__a3*((whirlpool__a2*whirlpool__a4)-(whirlpool__a1*whirlpool__a5)))-whirlpool__a2))*2),
  ((whirlpool__a6*2)+0.37))
}
#local whirlpool__c74 = function(whirlpool__a1, whirlpool__a2, whirlpool__a3, whirlpool__a4) {
  whirlpool__c75(whirlpool__a1,
  whirlpool__a2,
  exp((whirlpool__a3*whirlpool__u72)),
  cos((whirlpool__a3*whirlpool__u73)),
  sin((whirlpool__a3*whirlpool__u73)),
  whirlpool__a4)
}
#local whirlpool__value = function(x, y, z) {
  whirlpool__c74(x,
  y,
  (1/((((x*x)+(y*y))/max(0.2025,0.2025))+1)),
  z)
}
// colour channel
#local whirlpool__c79 = function(whirlpool__a1, whirlpool__a2) {
  select((whirlpool__a2-2),select((whirlpool__a2-1),
      (((((whirlpool__a1-whirlpool__a2)*0.05)+(-0.05))*(whirlpool__a1-whirlpool__a2))*(whirlpool__a1-whirlpool__a2)),
      ((((((whirlpool__a1-whirlpool__a2)*0.14999999999999997)+(-0.09999999999999998))*(
      whirlpool__a1-whirlpool__a2))+0.05)*(whirlpool__a1-whirlpool__a2))),select((whirlpool__a2-3),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.2749999999999999))+0.475)*(whirlpool__a1-whirlpool__a2))+0.3)*(
      whirlpool__a1-whirlpool__a2))+0.1),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.09999999999999998))+0.025000000000000022)*(
      whirlpool__a1-whirlpool__a2))+0.425)*(whirlpool__a1-whirlpool__a2))+0.6)))
}
#local whirlpool__c78 = function(whirlpool__a1) {
  whirlpool__c79(whirlpool__a1,
  min(floor(whirlpool__a1),3))
}
#local whirlpool__c77 = function(whirlpool__a1) {
  whirlpool__c78((min(max(whirlpool__a1,0),1)*4))
}
#local whirlpool__r = function(x, y, z) {
  whirlpool__c77(whirlpool__value(x,y,z))
}
// colour channel
#local whirlpool__c82 = function(whirlpool__a1, whirlpool__a2) {
  select((whirlpool__a2-2),select((whirlpool__a2-1),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.02500000000000005))+0.1)*(
      whirlpool__a1-whirlpool__a2))+0.07500000000000001)*(whirlpool__a1-whirlpool__a2))+0.05),
      (((((((whirlpool__a1-whirlpool__a2)*0.024999999999999967)+0.025000000000000022)*(
      whirlpool__a1-whirlpool__a2))+0.2)*(whirlpool__a1-whirlpool__a2))+0.2)),select((whirlpool__a2-3),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.19999999999999984))+0.2749999999999999)*(
      whirlpool__a1-whirlpool__a2))+0.32499999999999996)*(whirlpool__a1-whirlpool__a2))+0.45),
      (((((((whirlpool__a1-whirlpool__a2)*0.04999999999999982)+(-0.17500000000000004))*(
      whirlpool__a1-whirlpool__a2))+0.275)*(whirlpool__a1-whirlpool__a2))+0.85)))
}
#local whirlpool__c81 = function(whirlpool__a1) {
  whirlpool__c82(whirlpool__a1,
  min(floor(whirlpool__a1),3))
}
#local whirlpool__c80 = function(whirlpool__a1) {
  whirlpool__c81((min(max(whirlpool__a1,0),1)*4))
}
#local whirlpool__g = function(x, y, z) {
  whirlpool__c80(whirlpool__value(x,y,z))
}
// colour channel
#local whirlpool__c85 = function(whirlpool__a1, whirlpool__a2) {
  select((whirlpool__a2-2),select((whirlpool__a2-1),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.15000000000000013))+0.2750000000000001)*(
      whirlpool__a1-whirlpool__a2))+0.125)*(whirlpool__a1-whirlpool__a2))+0.15),
      (((((((whirlpool__a1-whirlpool__a2)*0.07500000000000023)+(-0.10000000000000003))*(
      whirlpool__a1-whirlpool__a2))+0.22499999999999998)*(whirlpool__a1-whirlpool__a2))+0.4)),select((whirlpool__a2-3),
      (((((((whirlpool__a1-whirlpool__a2)*(-0.15000000000000013))+0.19999999999999996)*(
      whirlpool__a1-whirlpool__a2))+0.25)*(whirlpool__a1-whirlpool__a2))+0.6),
      (((((((whirlpool__a1-whirlpool__a2)*0.050000000000000044)+(-0.1499999999999999))*(
      whirlpool__a1-whirlpool__a2))+0.2)*(whirlpool__a1-whirlpool__a2))+0.9)))
}
#local whirlpool__c84 = function(whirlpool__a1) {
  whirlpool__c85(whirlpool__a1,
  min(floor(whirlpool__a1),3))
}
#local whirlpool__c83 = function(whirlpool__a1) {
  whirlpool__c84((min(max(whirlpool__a1,0),1)*4))
}
#local whirlpool__b = function(x, y, z) {
  whirlpool__c83(whirlpool__value(x,y,z))
}
// the colour, exactly: each channel clamped to [0,1] inside its function
// (a function pattern wraps values outside [0,1])
#switch (whirlpool__k)
#case (0)
  average
  pigment_map {
    [1 function { max(0, min(1, whirlpool__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, whirlpool__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, whirlpool__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (1)
  function { max(0, min(1, whirlpool__value(x, y, z))) }
#break
#case (2)
  average
  pigment_map {
    [1 function { max(0, min(1, whirlpool__r(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <4, 0, 0, 0>] }]
    [1 function { max(0, min(1, whirlpool__g(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 4, 0, 0>] }]
    [1 function { max(0, min(1, whirlpool__b(x, y, z))) }
      color_map { [0 rgbt 0] [1 rgbt <0, 0, 4, 0>] }]
    [1 function { max(0, min(1, whirlpool__value(x, y, z))) }
      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]
  }
#break
#case (3)
  average
  density_map {
    [1 function { max(0, min(1, whirlpool__r(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { max(0, min(1, whirlpool__g(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { max(0, min(1, whirlpool__b(x, y, z))) }
      color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  }
#break
#case (4)
  #ifdef (whirlpool__fn) #undef whirlpool__fn #end
  #declare whirlpool__fn = function(x, y, z) { whirlpool__value(x, y, z) }
#break
#case (5)
  #ifdef (whirlpool__fn) #undef whirlpool__fn #end
  #declare whirlpool__fn = function(x, y, z) { whirlpool__r(x, y, z) }
#break
#case (6)
  #ifdef (whirlpool__fn) #undef whirlpool__fn #end
  #declare whirlpool__fn = function(x, y, z) { whirlpool__g(x, y, z) }
#break
#case (7)
  #ifdef (whirlpool__fn) #undef whirlpool__fn #end
  #declare whirlpool__fn = function(x, y, z) { whirlpool__b(x, y, z) }
#break
#case (8)
  #declare whirlpool_value = function(x, y, z) { whirlpool__value(x, y, z) }
  #declare whirlpool_r = function(x, y, z) { whirlpool__r(x, y, z) }
  #declare whirlpool_g = function(x, y, z) { whirlpool__g(x, y, z) }
  #declare whirlpool_b = function(x, y, z) { whirlpool__b(x, y, z) }
#break
#end
#end
#macro whirlpool_pigment(whirlpool__t) whirlpool__at(whirlpool__t, 0) #end
#macro whirlpool_normal(whirlpool__t) whirlpool__at(whirlpool__t, 1) #end
#macro whirlpool_transmit(whirlpool__t) whirlpool__at(whirlpool__t, 2) #end
#macro whirlpool_density(whirlpool__t) whirlpool__at(whirlpool__t, 3) #end
#macro whirlpool_function(whirlpool__t, whirlpool__c)
  #if (whirlpool__c < 0 | whirlpool__c > 3 | whirlpool__c != int(whirlpool__c))
    #error "whirlpool_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, blue)"
  #end
  whirlpool__at(whirlpool__t, 4 + whirlpool__c)
  function(x, y, z) { whirlpool__fn(x, y, z) }
#end
// the functions at the time the file is included
#ifdef (ntime) whirlpool__at(ntime, 8) #else whirlpool__at(0, 8) #end
#end
